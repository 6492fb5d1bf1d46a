# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c03.png"
mode: raw
resolution: 0.25
origin: [0.979685528390517, -1.082386328992644, 0.046527959749961746]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
