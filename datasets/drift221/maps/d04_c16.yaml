# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c16.png"
mode: raw
resolution: 0.25
origin: [-13.113977164945263, 4.972236708512646, -0.143007813253926]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
