# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c06.png"
mode: raw
resolution: 0.25
origin: [3.347883380728093, -1.2024708199138947, 0.06326947228928388]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
