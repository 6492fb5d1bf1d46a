# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c04.png"
mode: raw
resolution: 0.25
origin: [1.0047709297944225, -0.447867888879368, 0.0013311458625566456]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
