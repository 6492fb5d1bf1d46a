# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c25.png"
mode: raw
resolution: 0.25
origin: [3.7458315186534006, -1.6032874910652748, 0.027061472308675]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
