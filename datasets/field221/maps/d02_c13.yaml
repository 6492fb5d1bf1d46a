# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c13.png"
mode: raw
resolution: 0.25
origin: [2.377858099458033, -4.5364987533453025, 0.09603831521633778]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
