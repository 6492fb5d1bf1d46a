# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c07.png"
mode: raw
resolution: 0.25
origin: [-0.9917957243279178, 1.698101026244497, -0.052705674504110664]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
