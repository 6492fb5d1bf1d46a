# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c01.png"
mode: raw
resolution: 0.25
origin: [1.4258973411197273, 0.2270622926905158, 0.01699892115537801]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
