# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c03.png"
mode: raw
resolution: 0.25
origin: [2.3079458860415394, 0.5497314330498743, 0.028431133363667687]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
