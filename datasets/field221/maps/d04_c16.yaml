# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c16.png"
mode: raw
resolution: 0.25
origin: [2.1227765421053886, -0.06137705250945957, 0.01699218674607398]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
