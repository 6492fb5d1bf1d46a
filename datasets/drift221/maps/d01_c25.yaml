# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c25.png"
mode: raw
resolution: 0.25
origin: [-13.27292497285033, 20.27976900323287, -0.2200770733520094]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
