# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c06.png"
mode: raw
resolution: 0.25
origin: [2.181350294861852, -2.046107490790761, 0.03550013047495406]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
