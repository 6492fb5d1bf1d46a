# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c13.png"
mode: raw
resolution: 0.25
origin: [-6.546032257346418, 6.131198694255038, -0.11658670459414759]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
