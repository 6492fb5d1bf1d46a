# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c17.png"
mode: raw
resolution: 0.25
origin: [1.974762300433626, -5.136293955686472, 0.07634849656996646]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
