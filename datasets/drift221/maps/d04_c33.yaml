# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c33.png"
mode: raw
resolution: 0.25
origin: [-21.402548670104437, 18.06887803078767, -0.2340122146695609]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
