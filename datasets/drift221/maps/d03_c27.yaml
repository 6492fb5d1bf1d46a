# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c27.png"
mode: raw
resolution: 0.25
origin: [21.169021584628517, -23.340708318713773, 0.3138231917637214]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
