# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c14.png"
mode: raw
resolution: 0.25
origin: [1.2552554695766749, -1.5767443209599459, -0.005899567951374741]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
