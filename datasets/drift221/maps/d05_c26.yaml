# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c26.png"
mode: raw
resolution: 0.25
origin: [-7.327339576134349, 20.86441927657957, -0.241369069650708]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
