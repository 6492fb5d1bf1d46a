# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c02.png"
mode: raw
resolution: 0.25
origin: [-0.48980961909942966, 0.5687917717663267, -0.021382116106540512]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
