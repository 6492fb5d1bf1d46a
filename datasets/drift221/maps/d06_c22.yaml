# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c22.png"
mode: raw
resolution: 0.25
origin: [-15.6491303059064, 27.350699097725354, -0.33512112720760573]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
