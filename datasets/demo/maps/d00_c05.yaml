# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c05.png"
mode: raw
resolution: 0.25
origin: [-0.3552919665852667, 0.07544133576087964, -0.01584329453568986]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
