# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c07.png"
mode: raw
resolution: 0.25
origin: [-5.129484071917614, 4.620368802941471, -0.12478661749110491]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
