# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c15.png"
mode: raw
resolution: 0.25
origin: [12.969450258158215, -9.235567847480093, 0.18622637181124496]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
