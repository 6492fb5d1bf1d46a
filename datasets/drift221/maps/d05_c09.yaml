# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c09.png"
mode: raw
resolution: 0.25
origin: [-1.9158706309568188, 2.8835050329072853, -0.08221821383608378]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
