# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c28.png"
mode: raw
resolution: 0.25
origin: [-6.235262020743855, 17.39144783232135, -0.23266689773239044]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
