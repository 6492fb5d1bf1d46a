# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c09.png"
mode: raw
resolution: 0.25
origin: [2.3452086441749613, -0.5439631693079958, 0.01768238485791512]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
