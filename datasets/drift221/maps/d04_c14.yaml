# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c14.png"
mode: raw
resolution: 0.25
origin: [-12.423685212175087, 4.592045706328735, -0.14175607890175018]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
