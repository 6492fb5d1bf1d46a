# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c17.png"
mode: raw
resolution: 0.25
origin: [-4.95803704874866, 9.700957027363936, -0.16866337609819415]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
