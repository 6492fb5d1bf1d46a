# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c02.png"
mode: raw
resolution: 0.25
origin: [0.8931003932558192, -0.3004128778187723, 0.023992188640754593]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
