# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c21.png"
mode: raw
resolution: 0.25
origin: [4.466097229869845, -3.2220006465114333, 0.025581696011074757]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
