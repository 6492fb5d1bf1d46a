# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c12.png"
mode: raw
resolution: 0.25
origin: [3.083120468800608, -1.4525519718789628, 0.02335382394732025]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
