# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c06.png"
mode: raw
resolution: 0.25
origin: [0.632903751026181, -0.34692066511829517, 0.01238434149829877]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
