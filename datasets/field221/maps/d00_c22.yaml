# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c22.png"
mode: raw
resolution: 0.25
origin: [-0.06877656220548367, -2.870073138794207, 0.0313088010241096]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
