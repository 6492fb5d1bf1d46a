# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c06.png"
mode: raw
resolution: 0.25
origin: [-1.8118612286165932, 1.9815601725055854, -0.047615658501701234]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
