# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c16.png"
mode: raw
resolution: 0.25
origin: [-11.675317801684873, 15.757552973740562, -0.24092198699188713]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
