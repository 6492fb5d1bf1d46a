# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c12.png"
mode: raw
resolution: 0.25
origin: [5.0041977264102915, -5.428850415203757, 0.07507017098198494]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
