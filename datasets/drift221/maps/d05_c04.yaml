# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c04.png"
mode: raw
resolution: 0.25
origin: [-0.7296837967548528, 0.6295435073035502, -0.03777986562923723]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
