# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c07.png"
mode: raw
resolution: 0.25
origin: [2.196275830035547, -4.234194463103741, 0.12125544070545648]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
