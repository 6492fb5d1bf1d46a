# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c25.png"
mode: raw
resolution: 0.25
origin: [3.609022929666936, -0.9512480647423918, 0.02992292664799067]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
