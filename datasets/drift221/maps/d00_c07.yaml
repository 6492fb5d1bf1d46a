# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c07.png"
mode: raw
resolution: 0.25
origin: [-2.5813225993715925, 2.4288765717154224, -0.05652200151475548]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
