# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c13.png"
mode: raw
resolution: 0.25
origin: [-3.9301723775205097, 2.6711058581772007, -0.058934214601621966]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
