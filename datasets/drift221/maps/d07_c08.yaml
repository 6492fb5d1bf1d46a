# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c08.png"
mode: raw
resolution: 0.25
origin: [3.5130682413079386, -3.0521922509424066, 0.05498900961260656]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
