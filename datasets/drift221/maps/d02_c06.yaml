# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c06.png"
mode: raw
resolution: 0.25
origin: [1.77287914601095, -3.457403191256183, 0.0989979874016895]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
