# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c25.png"
mode: raw
resolution: 0.25
origin: [11.862565650021907, -22.874153404964176, 0.30077841045177056]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
