# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c30.png"
mode: raw
resolution: 0.25
origin: [-5.939359915800211, 4.96083679790751, -0.0695169056519971]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
