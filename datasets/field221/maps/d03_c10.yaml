# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c10.png"
mode: raw
resolution: 0.25
origin: [3.3711404609244164, -1.6260674368698358, 0.033482718940115515]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
