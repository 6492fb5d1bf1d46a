# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c14.png"
mode: raw
resolution: 0.25
origin: [11.546427482243041, -8.248542410299242, 0.16668033509020783]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
