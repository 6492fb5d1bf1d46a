# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c25.png"
mode: raw
resolution: 0.25
origin: [0.3819794944605288, -5.292453306415562, 0.05077841045177041]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
