# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c23.png"
mode: raw
resolution: 0.25
origin: [-9.07627973217274, 9.045539406998166, -0.13076466071745937]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
