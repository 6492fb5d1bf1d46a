# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c20.png"
mode: raw
resolution: 0.25
origin: [3.4325101666522246, -1.2262142336465098, 0.030117083546761042]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
