# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c09.png"
mode: raw
resolution: 0.25
origin: [-3.873621297106208, 2.5808760430208615, -0.05980030317795419]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
