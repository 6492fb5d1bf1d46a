# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c09.png"
mode: raw
resolution: 0.25
origin: [6.776620350422079, -3.725343320516212, 0.1076823848579151]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
