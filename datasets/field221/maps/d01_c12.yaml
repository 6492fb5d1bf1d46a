# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c12.png"
mode: raw
resolution: 0.25
origin: [3.9509574398940455, -1.729129787329455, 0.0489253049135567]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
