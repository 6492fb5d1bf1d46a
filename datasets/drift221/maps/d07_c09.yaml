# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c09.png"
mode: raw
resolution: 0.25
origin: [3.0290074062069294, -3.1039566666321976, 0.04994365526060705]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
