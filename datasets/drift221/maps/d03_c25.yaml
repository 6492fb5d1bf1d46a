# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c25.png"
mode: raw
resolution: 0.25
origin: [20.903857646575336, -21.20011241784797, 0.30021637504188037]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
