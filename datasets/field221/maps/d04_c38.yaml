# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c38.png"
mode: raw
resolution: 0.25
origin: [5.123532035378238, -7.183858136036787, 0.07447322064253202]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
