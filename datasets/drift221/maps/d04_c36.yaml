# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c36.png"
mode: raw
resolution: 0.25
origin: [-22.16445145001105, 23.00798965486501, -0.2663747851330821]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
