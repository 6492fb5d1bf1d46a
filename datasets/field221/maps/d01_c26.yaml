# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c26.png"
mode: raw
resolution: 0.25
origin: [3.4273166859441395, -0.9905806330890694, 0.029110811591468506]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
