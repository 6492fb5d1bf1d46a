# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c23.png"
mode: raw
resolution: 0.25
origin: [-17.179135838580553, 30.855444810875145, -0.3607646607174595]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
