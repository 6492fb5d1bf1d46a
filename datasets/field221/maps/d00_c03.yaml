# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c03.png"
mode: raw
resolution: 0.25
origin: [0.9985935171801504, -0.31219361590490263, 0.021418118560253673]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
