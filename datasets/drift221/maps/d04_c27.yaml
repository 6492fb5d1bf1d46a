# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c27.png"
mode: raw
resolution: 0.25
origin: [-23.41263077733864, 15.198340751642144, -0.22978200079124791]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
