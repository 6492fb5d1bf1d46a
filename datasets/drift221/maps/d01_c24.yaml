# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c24.png"
mode: raw
resolution: 0.25
origin: [-12.09298353848706, 17.59344751234591, -0.1972988409461687]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
