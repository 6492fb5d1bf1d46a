# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c21.png"
mode: raw
resolution: 0.25
origin: [-7.259360545586206, 6.479669756253737, -0.10917830583276127]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
