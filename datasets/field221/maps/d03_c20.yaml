# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c20.png"
mode: raw
resolution: 0.25
origin: [4.387492519175302, -3.086346306505736, 0.049615377810852734]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
