# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c26.png"
mode: raw
resolution: 0.25
origin: [11.600970374297335, -23.347881319225873, 0.30360329167983363]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
