# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c12.png"
mode: raw
resolution: 0.25
origin: [0.2243997487245205, -1.5835465582591755, -0.013181525734944854]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
