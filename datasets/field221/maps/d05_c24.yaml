# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c24.png"
mode: raw
resolution: 0.25
origin: [1.693333668103239, -0.8883275391313403, -0.008912712519479815]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
