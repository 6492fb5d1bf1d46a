# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c02.png"
mode: raw
resolution: 0.25
origin: [-1.0055501171426926, 1.1406345692327466, -0.041382116106540516]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
