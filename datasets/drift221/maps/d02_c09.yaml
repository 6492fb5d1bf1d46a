# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c09.png"
mode: raw
resolution: 0.25
origin: [3.2290884017235095, -5.202699237562748, 0.15323889115833214]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
