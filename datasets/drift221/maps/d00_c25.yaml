# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c25.png"
mode: raw
resolution: 0.25
origin: [-7.0862085562780655, 14.91969952773841, -0.2074490827158637]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
