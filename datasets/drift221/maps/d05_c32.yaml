# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c32.png"
mode: raw
resolution: 0.25
origin: [-7.015213749866827, 32.90586027671089, -0.32655466291105717]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
