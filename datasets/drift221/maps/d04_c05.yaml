# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c05.png"
mode: raw
resolution: 0.25
origin: [-5.237900076078685, 1.4318457721601892, -0.08056384015648863]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
