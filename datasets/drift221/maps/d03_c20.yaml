# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c20.png"
mode: raw
resolution: 0.25
origin: [17.577099177521134, -14.915990922664733, 0.2496153778108528]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
