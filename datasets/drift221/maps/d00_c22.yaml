# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c22.png"
mode: raw
resolution: 0.25
origin: [-7.575921332102797, 12.741955058995242, -0.18869119897589046]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
