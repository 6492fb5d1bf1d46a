# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c32.png"
mode: raw
resolution: 0.25
origin: [0.2876500415083061, -4.170880350387362, 0.03831557766778965]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
