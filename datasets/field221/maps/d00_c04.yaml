# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c04.png"
mode: raw
resolution: 0.25
origin: [1.5399315680648749, 0.1243435513675577, 0.03346030583558437]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
