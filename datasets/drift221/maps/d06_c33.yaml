# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c33.png"
mode: raw
resolution: 0.25
origin: [-22.016384491615142, 43.719838605987086, -0.38179418064080206]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
