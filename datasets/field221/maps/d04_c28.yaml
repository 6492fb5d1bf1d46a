# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c28.png"
mode: raw
resolution: 0.25
origin: [5.931568139812572, -3.866964465113476, 0.05671887839955009]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
