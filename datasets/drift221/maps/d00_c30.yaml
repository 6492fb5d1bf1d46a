# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c30.png"
mode: raw
resolution: 0.25
origin: [-5.140158896698349, 21.19335775684261, -0.2596217037919411]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
