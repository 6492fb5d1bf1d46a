# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c22.png"
mode: raw
resolution: 0.25
origin: [19.02761690915064, -16.752023573413762, 0.2636495846896826]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
