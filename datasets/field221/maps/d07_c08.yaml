# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c08.png"
mode: raw
resolution: 0.25
origin: [0.04092090798471926, 0.20477997106457713, -0.025010990387393458]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
