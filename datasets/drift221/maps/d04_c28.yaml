# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c28.png"
mode: raw
resolution: 0.25
origin: [-22.39022800206105, 15.10615894872813, -0.22328112160045002]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
