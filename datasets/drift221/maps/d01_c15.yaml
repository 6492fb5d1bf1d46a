# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c15.png"
mode: raw
resolution: 0.25
origin: [-5.760138945746438, 6.8783110065470705, -0.09973090250045946]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
