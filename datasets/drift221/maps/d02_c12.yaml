# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c12.png"
mode: raw
resolution: 0.25
origin: [5.991874036100493, -8.729248424520787, 0.206895312880861]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
