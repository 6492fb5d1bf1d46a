# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c10.png"
mode: raw
resolution: 0.25
origin: [-4.497718588109446, 4.176508418249146, -0.08620747416223347]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
