# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c07.png"
mode: raw
resolution: 0.25
origin: [-6.090365223022286, 2.4214528945360727, -0.0857286656640351]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
