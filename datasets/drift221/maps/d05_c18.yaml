# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c18.png"
mode: raw
resolution: 0.25
origin: [-5.470325223116211, 10.632919724685896, -0.17104523054329296]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
