# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c24.png"
mode: raw
resolution: 0.25
origin: [-22.093173137497207, 11.98456625819962, -0.21172541498993644]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
