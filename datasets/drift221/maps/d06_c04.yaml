# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c04.png"
mode: raw
resolution: 0.25
origin: [-2.3164253742096257, 2.4505962444896325, -0.0789906435459783]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
