# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c05.png"
mode: raw
resolution: 0.25
origin: [1.3175385189402387, -2.6191347014390693, 0.08318334077380583]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
