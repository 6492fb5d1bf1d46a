# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c12.png"
mode: raw
resolution: 0.25
origin: [9.447398078952324, -6.59855147260542, 0.14335382394732024]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
