# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c08.png"
mode: raw
resolution: 0.25
origin: [-0.5715221986613526, 1.666989911999974, -0.012774160618367749]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
