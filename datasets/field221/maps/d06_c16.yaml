# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c16.png"
mode: raw
resolution: 0.25
origin: [-5.557594667701289, 4.308746131417168, -0.08092198699188707]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
