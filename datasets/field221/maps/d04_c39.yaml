# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c39.png"
mode: raw
resolution: 0.25
origin: [5.034072470106667, -7.347614265100094, 0.07336627924094194]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
