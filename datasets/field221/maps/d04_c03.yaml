# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c03.png"
mode: raw
resolution: 0.25
origin: [-1.3092253298765986, 0.09136581368908442, -0.01759313982781891]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
