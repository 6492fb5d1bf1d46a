# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c30.png"
mode: raw
resolution: 0.25
origin: [2.63973469963785, -2.4843865957309266, 0.00922293690562493]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
