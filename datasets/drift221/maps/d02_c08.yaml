# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c08.png"
mode: raw
resolution: 0.25
origin: [1.960559495617364, -4.4895236792198245, 0.1263925153785614]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
