# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c04.png"
mode: raw
resolution: 0.25
origin: [-3.9992357420154137, 0.37232920430867666, -0.05571880501816806]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
