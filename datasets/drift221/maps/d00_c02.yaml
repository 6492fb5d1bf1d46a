# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c02.png"
mode: raw
resolution: 0.25
origin: [0.3198059079275009, 0.4909643257510281, 0.006119517950113172]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
