# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c17.png"
mode: raw
resolution: 0.25
origin: [15.025201976657968, -11.314320549862613, 0.2128356873587559]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
