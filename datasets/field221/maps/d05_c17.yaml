# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c17.png"
mode: raw
resolution: 0.25
origin: [2.755694186886016, -1.963564878856762, 0.0013366239018058664]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
