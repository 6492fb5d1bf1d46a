# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c07.png"
mode: raw
resolution: 0.25
origin: [2.082576322504093, -0.7174844009110276, 0.022564720840199698]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
