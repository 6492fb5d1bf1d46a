# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c08.png"
mode: raw
resolution: 0.25
origin: [-7.0229739622825305, 2.846851025659252, -0.09277416061836773]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
