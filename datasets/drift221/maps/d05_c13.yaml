# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c13.png"
mode: raw
resolution: 0.25
origin: [-4.018261397063889, 5.898938378114013, -0.13723000939452681]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
