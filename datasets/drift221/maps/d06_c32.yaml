# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c32.png"
mode: raw
resolution: 0.25
origin: [-21.50174425251153, 42.05044622920104, -0.3793722052020698]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
