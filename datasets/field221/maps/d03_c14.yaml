# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c14.png"
mode: raw
resolution: 0.25
origin: [3.65628404943258, -1.65486417407645, 0.026680335090207823]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
