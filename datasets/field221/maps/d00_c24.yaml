# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c24.png"
mode: raw
resolution: 0.25
origin: [0.04219600692632275, -3.423042024779363, 0.041617755994167165]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
