# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c13.png"
mode: raw
resolution: 0.25
origin: [-1.1031379188590764, 0.7359368637079997, -0.04167455975055796]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
