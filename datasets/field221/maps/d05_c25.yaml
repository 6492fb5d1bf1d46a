# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c25.png"
mode: raw
resolution: 0.25
origin: [2.451166527741383, -1.7763583823824267, -0.0006576776509744104]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
