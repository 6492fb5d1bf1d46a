# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c13.png"
mode: raw
resolution: 0.25
origin: [-8.839341549075572, 10.636569476848644, -0.18893421460162202]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
