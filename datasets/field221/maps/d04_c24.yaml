# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c24.png"
mode: raw
resolution: 0.25
origin: [3.314733289049117, -1.3178155077336982, 0.028274585010063625]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
