# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c15.png"
mode: raw
resolution: 0.25
origin: [-12.586056875039699, 4.7577323800928975, -0.14568666303010266]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
