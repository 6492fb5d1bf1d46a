# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c13.png"
mode: raw
resolution: 0.25
origin: [-0.402339460160861, -0.8699895937604414, 0.013413295405852382]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
