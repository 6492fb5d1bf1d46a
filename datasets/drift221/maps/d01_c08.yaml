# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c08.png"
mode: raw
resolution: 0.25
origin: [-3.460121814430014, 2.0105006230591957, -0.044971724049740605]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
