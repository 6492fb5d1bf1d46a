# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c33.png"
mode: raw
resolution: 0.25
origin: [-3.5845735417125475, 25.586389221450865, -0.28291382038502205]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
