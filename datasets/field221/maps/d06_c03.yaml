# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c03.png"
mode: raw
resolution: 0.25
origin: [-1.350759447830205, 0.6481777841937264, -0.04406373200606572]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
