# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c12.png"
mode: raw
resolution: 0.25
origin: [-2.7005992358325352, 2.1656353976220903, -0.0429775174750746]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
