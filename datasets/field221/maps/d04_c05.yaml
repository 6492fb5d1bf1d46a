# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c05.png"
mode: raw
resolution: 0.25
origin: [-1.450327743122429, 1.0274820803722544, -0.03056384015648862]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
