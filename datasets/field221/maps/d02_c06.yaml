# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c06.png"
mode: raw
resolution: 0.25
origin: [0.020505608580493107, -2.015769112877965, 0.03899798740168951]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
