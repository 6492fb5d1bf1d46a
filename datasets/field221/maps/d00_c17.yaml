# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c17.png"
mode: raw
resolution: 0.25
origin: [-1.3622220588236873, -0.01578925830960698, 0.010365205310203632]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
