# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c13.png"
mode: raw
resolution: 0.25
origin: [3.2621758562575023, -1.3068550004566135, 0.024341673502178977]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
