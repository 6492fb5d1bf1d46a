# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c14.png"
mode: raw
resolution: 0.25
origin: [-8.151578765103555, 8.269822831248474, -0.14096955169000813]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
