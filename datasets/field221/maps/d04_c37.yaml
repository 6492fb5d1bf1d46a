# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c37.png"
mode: raw
resolution: 0.25
origin: [6.389616719611877, -8.301393093036287, 0.08988137835976129]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
