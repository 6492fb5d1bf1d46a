# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c12.png"
mode: raw
resolution: 0.25
origin: [0.1089006053207573, -1.2299838817358308, 0.020482807234535258]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
