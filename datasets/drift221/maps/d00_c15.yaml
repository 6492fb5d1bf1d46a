# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c15.png"
mode: raw
resolution: 0.25
origin: [-8.135868417444499, 9.040889113065763, -0.14945321706427736]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
