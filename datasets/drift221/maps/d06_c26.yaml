# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c26.png"
mode: raw
resolution: 0.25
origin: [-18.734350264654573, 33.48236845238916, -0.35648197729689834]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
