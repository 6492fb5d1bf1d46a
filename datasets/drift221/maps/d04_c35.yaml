# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c35.png"
mode: raw
resolution: 0.25
origin: [-22.227923019695332, 22.290104752043238, -0.26087510669481034]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
