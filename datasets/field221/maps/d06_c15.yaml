# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c15.png"
mode: raw
resolution: 0.25
origin: [-5.531521152286105, 4.246688530653537, -0.08280153220274795]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
