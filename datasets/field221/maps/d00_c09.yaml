# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c09.png"
mode: raw
resolution: 0.25
origin: [0.17554400140653093, -0.19047847261851206, 0.011452042309983786]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
