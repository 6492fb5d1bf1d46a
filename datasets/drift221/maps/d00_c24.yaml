# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c24.png"
mode: raw
resolution: 0.25
origin: [-7.297249612094851, 14.399508602841472, -0.1983822440058329]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
