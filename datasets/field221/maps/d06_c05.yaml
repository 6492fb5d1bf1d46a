# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c05.png"
mode: raw
resolution: 0.25
origin: [-2.4356687395120034, 1.7091051344541712, -0.058550500128334716]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
