# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c22.png"
mode: raw
resolution: 0.25
origin: [-6.980013584333175, 16.131417598139475, -0.2141003315647409]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
