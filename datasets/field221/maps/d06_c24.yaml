# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c24.png"
mode: raw
resolution: 0.25
origin: [-8.955436045490893, 9.32484407542322, -0.12745050907260344]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
