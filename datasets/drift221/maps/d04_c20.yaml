# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c20.png"
mode: raw
resolution: 0.25
origin: [-16.902444752275613, 7.20816164466208, -0.16988291645323897]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
