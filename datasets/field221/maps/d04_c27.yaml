# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c27.png"
mode: raw
resolution: 0.25
origin: [4.3847747162768025, -2.621514714747705, 0.04021799920875217]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
