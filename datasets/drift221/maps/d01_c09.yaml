# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c09.png"
mode: raw
resolution: 0.25
origin: [-3.606461170840043, 3.1183803446292577, -0.05139345802808792]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
