# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c08.png"
mode: raw
resolution: 0.25
origin: [-3.4337640065363058, 2.2103205902499132, -0.060782149089474054]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
