# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c32.png"
mode: raw
resolution: 0.25
origin: [-4.7337306114792375, 4.495251223624299, -0.05937220520206959]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
