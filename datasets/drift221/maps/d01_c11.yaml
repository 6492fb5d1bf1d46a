# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c11.png"
mode: raw
resolution: 0.25
origin: [-4.543049426080414, 4.103415995141667, -0.07181164630666664]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
