# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c03.png"
mode: raw
resolution: 0.25
origin: [-0.05037508186610877, -0.4112433976829372, 0.001787047844122468]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
