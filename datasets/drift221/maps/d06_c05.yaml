# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c05.png"
mode: raw
resolution: 0.25
origin: [-3.7702863878231483, 3.569315692275164, -0.1085505001283347]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
