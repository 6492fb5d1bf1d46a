# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c05.png"
mode: raw
resolution: 0.25
origin: [3.3735157137958875, -2.326701814685266, 0.05570832254396432]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
