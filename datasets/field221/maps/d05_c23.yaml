# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c23.png"
mode: raw
resolution: 0.25
origin: [1.9444486840199557, -1.0593843164482533, -0.007059006844871745]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
