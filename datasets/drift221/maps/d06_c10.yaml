# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c10.png"
mode: raw
resolution: 0.25
origin: [-7.47499496849886, 8.07069176359799, -0.16667542456665901]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
