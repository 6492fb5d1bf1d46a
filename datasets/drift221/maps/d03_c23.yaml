# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c23.png"
mode: raw
resolution: 0.25
origin: [21.0245468864293, -19.27632073085875, 0.29270567295759636]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
