# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c11.png"
mode: raw
resolution: 0.25
origin: [2.5729462234677833, -1.3570777969193024, 0.02135153048624935]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
