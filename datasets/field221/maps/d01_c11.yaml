# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c11.png"
mode: raw
resolution: 0.25
origin: [3.346980259278748, -1.4002723692904122, 0.038188353693333364]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
