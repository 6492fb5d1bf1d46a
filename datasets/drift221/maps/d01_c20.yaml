# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c20.png"
mode: raw
resolution: 0.25
origin: [-8.918771569931584, 11.86122781814966, -0.15265018908180167]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
