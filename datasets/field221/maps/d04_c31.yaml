# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c31.png"
mode: raw
resolution: 0.25
origin: [7.774524167279695, -7.067444778402219, 0.085212520651307]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
