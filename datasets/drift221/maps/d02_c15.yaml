# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c15.png"
mode: raw
resolution: 0.25
origin: [7.925905309873436, -11.791953020523657, 0.23678611695530907]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
