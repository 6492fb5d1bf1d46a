# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c07.png"
mode: raw
resolution: 0.25
origin: [-3.5109638604873505, 2.119189147063211, -0.0474352791598003]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
