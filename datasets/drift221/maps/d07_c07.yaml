# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c07.png"
mode: raw
resolution: 0.25
origin: [3.139645059364657, -2.638865111223054, 0.05092433229739819]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
