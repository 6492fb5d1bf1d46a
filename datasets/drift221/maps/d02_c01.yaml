# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c01.png"
mode: raw
resolution: 0.25
origin: [1.9319912844110303, -0.6606578400773548, 0.05038955446910592]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
