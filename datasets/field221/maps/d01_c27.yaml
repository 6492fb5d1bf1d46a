# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c27.png"
mode: raw
resolution: 0.25
origin: [3.8178467471689537, -1.4329403623628778, 0.03331625482291467]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
