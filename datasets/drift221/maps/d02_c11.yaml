# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c11.png"
mode: raw
resolution: 0.25
origin: [5.334651015591665, -7.621467517575403, 0.19396338708225697]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
