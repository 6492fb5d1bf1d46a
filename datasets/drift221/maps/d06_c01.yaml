# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c01.png"
mode: raw
resolution: 0.25
origin: [-0.10083365543822242, 0.7122511782879464, -0.013421302465756745]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
