# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c10.png"
mode: raw
resolution: 0.25
origin: [0.6889006423926274, -3.251812660931207, 0.06886432276462799]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
