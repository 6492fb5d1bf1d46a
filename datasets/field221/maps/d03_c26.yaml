# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c26.png"
mode: raw
resolution: 0.25
origin: [4.96248284673439, -4.824881360504075, 0.056819703118376245]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
