# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c10.png"
mode: raw
resolution: 0.25
origin: [-0.8184674009102817, 0.5068803744748904, -0.03542151328314175]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
