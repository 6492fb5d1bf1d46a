# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c14.png"
mode: raw
resolution: 0.25
origin: [3.7936068967791483, -1.7701031586725313, 0.04267167607642194]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
