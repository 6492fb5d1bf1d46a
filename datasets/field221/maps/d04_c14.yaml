# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c14.png"
mode: raw
resolution: 0.25
origin: [0.3311444225543762, 0.7501582094047321, -0.001756078901750219]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
