# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c14.png"
mode: raw
resolution: 0.25
origin: [7.219914779396442, -10.225867771105008, 0.22468532263282898]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
