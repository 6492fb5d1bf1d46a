# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c26.png"
mode: raw
resolution: 0.25
origin: [3.5438359816091394, -3.184774732931935, 0.01863093034929212]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
