# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c36.png"
mode: raw
resolution: 0.25
origin: [6.481085267392058, -8.487201731813835, 0.09362521486691805]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
