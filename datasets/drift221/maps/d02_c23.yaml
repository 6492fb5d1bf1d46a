# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c23.png"
mode: raw
resolution: 0.25
origin: [8.870219310289507, -18.65423563123105, 0.2554924427026479]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
