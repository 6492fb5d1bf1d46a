# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c09.png"
mode: raw
resolution: 0.25
origin: [0.7937086793219641, -1.1619315681502747, 0.007781786163916201]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
