# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c11.png"
mode: raw
resolution: 0.25
origin: [-0.595957675454692, 1.9608853468787604, -0.01633855744092429]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
