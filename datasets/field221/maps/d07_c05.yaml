# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c05.png"
mode: raw
resolution: 0.25
origin: [1.66311604057296, -0.7617360804477937, 0.005708322543964313]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
