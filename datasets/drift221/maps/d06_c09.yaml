# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c09.png"
mode: raw
resolution: 0.25
origin: [-6.712428623822106, 7.02335701200406, -0.14980030317795417]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
