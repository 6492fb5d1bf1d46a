# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c29.png"
mode: raw
resolution: 0.25
origin: [-19.857958741756455, 36.31362818576803, -0.3577166189792155]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
