# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c24.png"
mode: raw
resolution: 0.25
origin: [-17.794356174221857, 32.77757345476626, -0.36745050907260357]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
