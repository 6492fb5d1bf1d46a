# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c05.png"
mode: raw
resolution: 0.25
origin: [-0.6807256037760168, 1.5330931487700397, -0.020966394552121348]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
