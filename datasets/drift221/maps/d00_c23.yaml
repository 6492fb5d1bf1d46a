# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c23.png"
mode: raw
resolution: 0.25
origin: [-7.256106300044589, 13.5434599581136, -0.19878731886963902]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
