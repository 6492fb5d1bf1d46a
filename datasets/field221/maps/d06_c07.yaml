# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c07.png"
mode: raw
resolution: 0.25
origin: [-3.096206566470112, 1.6220502063010191, -0.05478661749110494]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
