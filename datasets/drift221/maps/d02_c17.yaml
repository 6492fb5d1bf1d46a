# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c17.png"
mode: raw
resolution: 0.25
origin: [8.895182384933742, -13.813812335529429, 0.24634849656996657]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
