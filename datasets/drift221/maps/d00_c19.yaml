# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c19.png"
mode: raw
resolution: 0.25
origin: [-9.201599373405742, 12.011731307869201, -0.1833608577655834]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
