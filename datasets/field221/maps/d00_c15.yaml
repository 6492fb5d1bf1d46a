# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c15.png"
mode: raw
resolution: 0.25
origin: [-1.3538917742491545, 0.08131953718654253, 0.0005467829357226471]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
