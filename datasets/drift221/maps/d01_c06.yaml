# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c06.png"
mode: raw
resolution: 0.25
origin: [-2.5224916855815858, 1.2548303547551405, -0.02767351117078566]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
