# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c18.png"
mode: raw
resolution: 0.25
origin: [0.014696303862305804, -3.6808339931957206, 0.045721259415075405]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
