# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c38.png"
mode: raw
resolution: 0.25
origin: [-22.00278665457438, 28.319474275664238, -0.30552677935746814]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
