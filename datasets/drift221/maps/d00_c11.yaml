# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c11.png"
mode: raw
resolution: 0.25
origin: [-5.455990680153573, 4.485721188116221, -0.09661229136945056]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
