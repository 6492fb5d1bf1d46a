# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c29.png"
mode: raw
resolution: 0.25
origin: [3.7484348409125547, -1.3344449024437102, 0.032514695296726605]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
