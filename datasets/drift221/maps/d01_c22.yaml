# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c22.png"
mode: raw
resolution: 0.25
origin: [-10.546103133495903, 14.452218799898796, -0.17376058746446962]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
