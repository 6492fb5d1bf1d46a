# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c23.png"
mode: raw
resolution: 0.25
origin: [2.7883053602618992, -0.981221330139137, 0.026477487524920913]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
