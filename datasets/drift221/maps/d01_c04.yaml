# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c04.png"
mode: raw
resolution: 0.25
origin: [-0.39518558421006944, 0.7268416214024797, 0.0042320639536832065]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
