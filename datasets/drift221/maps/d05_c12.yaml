# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c12.png"
mode: raw
resolution: 0.25
origin: [-3.9260600443943283, 5.075207196817234, -0.13318152573494482]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
