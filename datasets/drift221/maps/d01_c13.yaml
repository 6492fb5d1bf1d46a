# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c13.png"
mode: raw
resolution: 0.25
origin: [-5.499220684802074, 5.66306664655963, -0.09073941222655421]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
