# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c06.png"
mode: raw
resolution: 0.25
origin: [-0.029646604269971233, 0.11816304142903444, -0.02449986952504595]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
