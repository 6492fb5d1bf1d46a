# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c16.png"
mode: raw
resolution: 0.25
origin: [8.357374263440718, -12.51180241461574, 0.23918990097485743]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
