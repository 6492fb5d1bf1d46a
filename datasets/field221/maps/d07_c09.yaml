# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c09.png"
mode: raw
resolution: 0.25
origin: [-1.071872247775765, 0.8424869045531643, -0.040056344739392964]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
