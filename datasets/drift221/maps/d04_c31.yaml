# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c31.png"
mode: raw
resolution: 0.25
origin: [-21.47314798989738, 16.064432091239667, -0.22478747934869311]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
