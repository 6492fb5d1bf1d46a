# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c17.png"
mode: raw
resolution: 0.25
origin: [4.688791342099444, -2.3190418543215214, 0.04283568735875589]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
