# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c09.png"
mode: raw
resolution: 0.25
origin: [3.236603355672946, -0.9238045369990597, 0.03860654197191209]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
