# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c30.png"
mode: raw
resolution: 0.25
origin: [-0.07558318881091108, -4.731953610014694, 0.04037829620805901]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
