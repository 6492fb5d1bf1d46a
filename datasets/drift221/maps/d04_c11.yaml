# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c11.png"
mode: raw
resolution: 0.25
origin: [-9.968992027134776, 4.4570631804798255, -0.12633855744092426]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
