# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d07_c10.png"
mode: raw
resolution: 0.25
origin: [4.0235352904610195, -4.064202036533826, 0.06457848671685827]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
