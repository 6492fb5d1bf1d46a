# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c08.png"
mode: raw
resolution: 0.25
origin: [5.372356791500905, -2.637382286497626, 0.09425425955234581]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
