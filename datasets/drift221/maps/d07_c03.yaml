# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c03.png"
mode: raw
resolution: 0.25
origin: [1.3152232639111965, -0.7770038465980273, 0.02480335468846189]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
