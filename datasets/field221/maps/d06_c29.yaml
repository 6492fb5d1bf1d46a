# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c29.png"
mode: raw
resolution: 0.25
origin: [-5.544738830483579, 4.828670883733744, -0.0677166189792153]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
