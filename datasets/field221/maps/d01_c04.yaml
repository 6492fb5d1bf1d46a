# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c04.png"
mode: raw
resolution: 0.25
origin: [3.193954618317018, -0.44595975570900953, 0.044232063953683204]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
