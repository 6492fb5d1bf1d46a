# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c16.png"
mode: raw
resolution: 0.25
origin: [-6.4082766836297065, 8.167988234996335, -0.10974796282477507]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
