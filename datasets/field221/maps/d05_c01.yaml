# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c01.png"
mode: raw
resolution: 0.25
origin: [-0.07888412893041075, -0.00622680802909148, -0.0016925770855498227]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
