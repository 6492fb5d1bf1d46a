# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c13.png"
mode: raw
resolution: 0.25
origin: [10.406891553900119, -7.156108684522218, 0.15434167350217898]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
