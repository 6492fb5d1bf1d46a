# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c19.png"
mode: raw
resolution: 0.25
origin: [4.628362334748842, -1.7090073851545515, 0.04307554104953184]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
