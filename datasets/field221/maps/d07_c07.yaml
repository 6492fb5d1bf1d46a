# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c07.png"
mode: raw
resolution: 0.25
origin: [0.30292612711176736, 0.039378992587036366, -0.01907566770260182]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
