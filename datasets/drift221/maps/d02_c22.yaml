# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c22.png"
mode: raw
resolution: 0.25
origin: [7.34252304058373, -16.149662050331642, 0.22885808744871672]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
