# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c14.png"
mode: raw
resolution: 0.25
origin: [-9.956082961083164, 12.268574355521427, -0.2063254870686016]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
