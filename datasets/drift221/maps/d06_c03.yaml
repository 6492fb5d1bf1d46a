# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c03.png"
mode: raw
resolution: 0.25
origin: [-2.138356941759287, 1.605194238989143, -0.07406373200606571]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
