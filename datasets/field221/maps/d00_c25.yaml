# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c25.png"
mode: raw
resolution: 0.25
origin: [-0.0031444607121904333, -4.088841687784573, 0.04255091728413637]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
