# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c22.png"
mode: raw
resolution: 0.25
origin: [-18.76633879340762, 8.640417192720289, -0.18003012574941732]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
