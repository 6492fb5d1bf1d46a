# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c29.png"
mode: raw
resolution: 0.25
origin: [2.7074306064107145, -2.7198091137470457, 0.008986477837402815]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
