# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c02.png"
mode: raw
resolution: 0.25
origin: [-2.3835113063913544, -0.47002443998491317, -0.030783720876385617]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
