# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c27.png"
mode: raw
resolution: 0.25
origin: [-7.232930265703484, 6.742295820487481, -0.09183626023231371]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
