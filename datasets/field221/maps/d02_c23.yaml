# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c23.png"
mode: raw
resolution: 0.25
origin: [-1.378379940138712, -3.117986721122711, 0.025492442702647777]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
