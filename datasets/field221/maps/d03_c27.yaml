# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c27.png"
mode: raw
resolution: 0.25
origin: [3.917955791339254, -3.808881112159873, 0.043823191763721306]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
