# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c16.png"
mode: raw
resolution: 0.25
origin: [4.7490737795678655, -1.50637530868997, 0.05025203717522491]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
