# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c32.png"
mode: raw
resolution: 0.25
origin: [-21.79983803529399, 18.029307614227058, -0.23644707617993602]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
