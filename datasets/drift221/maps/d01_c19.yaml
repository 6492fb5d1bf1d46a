# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c19.png"
mode: raw
resolution: 0.25
origin: [-7.752212416282014, 10.195023716884721, -0.13245598426108574]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
