# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c24.png"
mode: raw
resolution: 0.25
origin: [20.79699178810979, -20.15144565718994, 0.2944301941295811]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
