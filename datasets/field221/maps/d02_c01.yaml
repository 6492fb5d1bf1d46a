# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c01.png"
mode: raw
resolution: 0.25
origin: [1.668130647857263, -0.5928490200179821, 0.040389554469105915]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
