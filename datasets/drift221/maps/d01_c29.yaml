# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c29.png"
mode: raw
resolution: 0.25
origin: [-15.51814182872933, 26.548114535937987, -0.25748530470327347]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
