# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c28.png"
mode: raw
resolution: 0.25
origin: [-19.50247474046179, 35.08055859856018, -0.3552489999714499]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
