# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c26.png"
mode: raw
resolution: 0.25
origin: [21.957240412783136, -22.862799533712206, 0.3168197031183764]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
