# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c25.png"
mode: raw
resolution: 0.25
origin: [4.542109057660641, -4.195550482973325, 0.05021637504188025]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
