# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c06.png"
mode: raw
resolution: 0.25
origin: [-1.4028752479431206, 1.2235988510609834, -0.028695560251727953]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
