# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c03.png"
mode: raw
resolution: 0.25
origin: [1.8077807713107936, -1.5351828747587974, 0.07652795974996175]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
