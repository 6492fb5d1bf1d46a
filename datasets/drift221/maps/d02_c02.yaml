# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c02.png"
mode: raw
resolution: 0.25
origin: [1.6035991549788327, -1.1641836742043075, 0.05863026693648908]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
