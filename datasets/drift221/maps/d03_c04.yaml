# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c04.png"
mode: raw
resolution: 0.25
origin: [3.4759587088528088, -0.2880092225959683, 0.056481306127837576]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
