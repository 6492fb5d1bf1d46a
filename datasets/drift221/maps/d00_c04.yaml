# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c04.png"
mode: raw
resolution: 0.25
origin: [0.08528247140403689, 1.377000159692335, -0.0065396941644156326]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
