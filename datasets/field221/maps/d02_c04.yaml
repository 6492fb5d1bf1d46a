# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c04.png"
mode: raw
resolution: 0.25
origin: [-0.22374788527860612, -1.2949359795509732, 0.027965003908078503]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
