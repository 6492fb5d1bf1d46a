# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c12.png"
mode: raw
resolution: 0.25
origin: [-4.495770325525405, 4.488599161309786, -0.0710746950864433]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
