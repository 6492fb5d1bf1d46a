# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c21.png"
mode: raw
resolution: 0.25
origin: [-5.430874158961921, 13.246238687415614, -0.1844183039889253]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
