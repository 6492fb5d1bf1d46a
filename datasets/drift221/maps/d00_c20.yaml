# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c20.png"
mode: raw
resolution: 0.25
origin: [-8.912985876355947, 12.546605621058507, -0.1879968103643236]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
