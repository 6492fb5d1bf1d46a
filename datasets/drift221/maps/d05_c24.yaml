# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c24.png"
mode: raw
resolution: 0.25
origin: [-8.405366862885518, 20.472058373438113, -0.2489127125194799]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
