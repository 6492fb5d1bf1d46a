# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c01.png"
mode: raw
resolution: 0.25
origin: [-0.2694255446048014, 0.10474010246061116, -0.011692577085549823]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
