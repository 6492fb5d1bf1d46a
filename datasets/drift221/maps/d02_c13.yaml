# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c13.png"
mode: raw
resolution: 0.25
origin: [7.022783806998705, -9.577795629730984, 0.22603831521633783]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
