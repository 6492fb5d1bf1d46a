# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c14.png"
mode: raw
resolution: 0.25
origin: [2.164315371625377, -4.356617982657458, 0.08468532263282891]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
