# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c27.png"
mode: raw
resolution: 0.25
origin: [-19.409839793081723, 34.87136725455779, -0.3618362602323139]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
