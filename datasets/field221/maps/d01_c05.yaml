# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c05.png"
mode: raw
resolution: 0.25
origin: [3.187774212532532, -1.1497923633253064, 0.04587252871613143]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
