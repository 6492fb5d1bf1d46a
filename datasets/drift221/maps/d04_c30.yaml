# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c30.png"
mode: raw
resolution: 0.25
origin: [-21.70575791120514, 15.344963662971606, -0.21934696632259867]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
