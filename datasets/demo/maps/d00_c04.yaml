# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c04.png"
mode: raw
resolution: 0.25
origin: [0.27117694860623526, -0.11034433159132145, 0.0081830163325633]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
