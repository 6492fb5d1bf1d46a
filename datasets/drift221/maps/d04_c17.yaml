# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c17.png"
mode: raw
resolution: 0.25
origin: [-12.653625319300927, 4.414544137485316, -0.1339037787760232]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
