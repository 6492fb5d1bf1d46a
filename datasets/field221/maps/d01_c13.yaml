# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c13.png"
mode: raw
resolution: 0.25
origin: [3.612558609895995, -1.3402731380471526, 0.039260587773445786]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
