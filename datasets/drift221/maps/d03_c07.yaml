# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c07.png"
mode: raw
resolution: 0.25
origin: [5.041146279583522, -2.083477238104435, 0.08972887174519459]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
