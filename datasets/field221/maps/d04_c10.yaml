# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c10.png"
mode: raw
resolution: 0.25
origin: [-1.1820084779694695, 2.024946606161059, -0.019282617972150362]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
