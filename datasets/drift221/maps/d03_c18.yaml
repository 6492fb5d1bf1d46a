# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c18.png"
mode: raw
resolution: 0.25
origin: [15.935305473892825, -12.584792564697354, 0.22516874157606176]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
