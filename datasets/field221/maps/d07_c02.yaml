# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c02.png"
mode: raw
resolution: 0.25
origin: [0.36750149588412534, 0.09456249676545672, 0.00399218864075459]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
