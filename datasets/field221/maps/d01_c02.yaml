# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c02.png"
mode: raw
resolution: 0.25
origin: [1.262072980985043, 0.21072720189015592, 0.018411410208952914]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
