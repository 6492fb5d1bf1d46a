# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c11.png"
mode: raw
resolution: 0.25
origin: [8.2279517573067, -5.769260172494614, 0.13135153048624934]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
