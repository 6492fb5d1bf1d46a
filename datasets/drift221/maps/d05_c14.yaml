# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c14.png"
mode: raw
resolution: 0.25
origin: [-4.393789638244559, 6.903028186562919, -0.14589956795137474]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
