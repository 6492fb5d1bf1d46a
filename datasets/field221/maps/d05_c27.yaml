# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c27.png"
mode: raw
resolution: 0.25
origin: [3.196912839733196, -2.944483043544368, 0.013223374035203413]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
