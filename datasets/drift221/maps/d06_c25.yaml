# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c25.png"
mode: raw
resolution: 0.25
origin: [-17.64330178634737, 32.740905139748904, -0.3597891313432168]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
