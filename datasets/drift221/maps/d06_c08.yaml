# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c08.png"
mode: raw
resolution: 0.25
origin: [-5.868330869343885, 5.925391138550292, -0.14078214908947403]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
