# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c11.png"
mode: raw
resolution: 0.25
origin: [3.825142331556375, -4.439189360121651, 0.06018658812402234]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
