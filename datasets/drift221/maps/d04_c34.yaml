# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c34.png"
mode: raw
resolution: 0.25
origin: [-22.04233521234491, 20.842974249747126, -0.2525525788612372]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
