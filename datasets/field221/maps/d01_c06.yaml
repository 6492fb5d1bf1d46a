# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c06.png"
mode: raw
resolution: 0.25
origin: [2.4614696748886207, -0.9681240601545166, 0.032326488829214337]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
