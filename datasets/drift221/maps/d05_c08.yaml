# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c08.png"
mode: raw
resolution: 0.25
origin: [-1.7570063577737818, 2.6055027560707376, -0.07521853144656118]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
