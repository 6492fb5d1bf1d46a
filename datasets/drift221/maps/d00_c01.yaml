# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c01.png"
mode: raw
resolution: 0.25
origin: [0.11618534956658624, 0.3290173303030201, 0.006261598883328426]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
