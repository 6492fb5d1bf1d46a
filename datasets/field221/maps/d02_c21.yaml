# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c21.png"
mode: raw
resolution: 0.25
origin: [-2.3982022099524505, -1.4405269365241433, 0.010545013088988562]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
