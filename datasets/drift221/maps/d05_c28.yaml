# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c28.png"
mode: raw
resolution: 0.25
origin: [-7.763368199307935, 24.751746101204184, -0.2705766985728357]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
