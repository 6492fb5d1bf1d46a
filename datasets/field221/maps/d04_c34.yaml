# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c34.png"
mode: raw
resolution: 0.25
origin: [6.8720967617711155, -7.217570766158213, 0.08744742113876292]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
