# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c01.png"
mode: raw
resolution: 0.25
origin: [0.48374040186245365, 0.4507991374636795, 0.006998921155378009]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
