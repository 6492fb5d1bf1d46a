# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c02.png"
mode: raw
resolution: 0.25
origin: [2.4012923958864993, 0.09927741055038919, 0.04439077999867727]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
