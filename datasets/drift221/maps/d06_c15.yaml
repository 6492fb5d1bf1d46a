# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c15.png"
mode: raw
resolution: 0.25
origin: [-11.201040304276006, 14.534099742439844, -0.23280153220274802]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
