# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c10.png"
mode: raw
resolution: 0.25
origin: [-9.559130383517399, 4.069111709847266, -0.11928261797215033]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
