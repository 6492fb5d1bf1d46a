# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c05.png"
mode: raw
resolution: 0.25
origin: [-1.3259281449548777, 1.65091546870164, -0.05342319396043611]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
