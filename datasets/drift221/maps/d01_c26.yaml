# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c26.png"
mode: raw
resolution: 0.25
origin: [-14.034667854544045, 21.818399659951368, -0.2308891884085316]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
