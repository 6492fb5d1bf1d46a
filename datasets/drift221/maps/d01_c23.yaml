# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c23.png"
mode: raw
resolution: 0.25
origin: [-11.306031367292213, 15.773354258813054, -0.1799509775928184]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
