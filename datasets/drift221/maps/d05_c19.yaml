# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c19.png"
mode: raw
resolution: 0.25
origin: [-5.644833451404431, 11.977832548702107, -0.18141402801242976]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
