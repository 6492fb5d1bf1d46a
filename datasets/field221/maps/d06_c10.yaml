# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c10.png"
mode: raw
resolution: 0.25
origin: [-4.157487373736593, 2.77700939012243, -0.06667542456665901]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
