# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c12.png"
mode: raw
resolution: 0.25
origin: [-10.539522386484528, 4.589593809839982, -0.12839753657861475]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
