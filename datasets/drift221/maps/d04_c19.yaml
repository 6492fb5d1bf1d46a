# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c19.png"
mode: raw
resolution: 0.25
origin: [-14.54779710699114, 5.551325061526898, -0.14692445895046816]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
