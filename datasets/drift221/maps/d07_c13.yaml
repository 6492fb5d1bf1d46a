# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c13.png"
mode: raw
resolution: 0.25
origin: [6.186506745314752, -5.923310359639242, 0.08832544024944204]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
