# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c20.png"
mode: raw
resolution: 0.25
origin: [7.689573787116399, -14.707428863098787, 0.22431129382436743]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
