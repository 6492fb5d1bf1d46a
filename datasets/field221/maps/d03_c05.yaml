# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c05.png"
mode: raw
resolution: 0.25
origin: [0.4811134277963449, 0.773635684936842, -0.00031362261419038903]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
