# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c26.png"
mode: raw
resolution: 0.25
origin: [-8.110028833114622, 17.28465067301421, -0.23858082520636992]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
