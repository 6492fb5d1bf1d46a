# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c06.png"
mode: raw
resolution: 0.25
origin: [-2.9422498055648703, 1.9600448216610005, -0.05655306069631184]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
