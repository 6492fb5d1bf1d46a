# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c17.png"
mode: raw
resolution: 0.25
origin: [-7.233686603700069, 9.286955932722906, -0.1264832594504592]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
