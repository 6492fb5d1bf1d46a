# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c18.png"
mode: raw
resolution: 0.25
origin: [7.5211378657217605, -13.669396013542432, 0.2257212594150755]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
