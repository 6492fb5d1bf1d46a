# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c16.png"
mode: raw
resolution: 0.25
origin: [-7.6100054791551734, 9.285842283001497, -0.1463853962946616]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
