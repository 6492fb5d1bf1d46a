# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c16.png"
mode: raw
resolution: 0.25
origin: [1.0986440420863817, -1.5574791292209897, -0.015322406170142513]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
