# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c21.png"
mode: raw
resolution: 0.25
origin: [18.551191675759057, -15.999801037245716, 0.2581232971927019]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
