# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c04.png"
mode: raw
resolution: 0.25
origin: [2.2482306328498574, -1.57737840228518, 0.04133114586255665]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
