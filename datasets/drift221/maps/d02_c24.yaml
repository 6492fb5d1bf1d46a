# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c24.png"
mode: raw
resolution: 0.25
origin: [10.296709391262025, -20.760841467786033, 0.273707489148766]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
