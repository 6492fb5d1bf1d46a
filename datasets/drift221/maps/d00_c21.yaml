# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c21.png"
mode: raw
resolution: 0.25
origin: [-8.032109282445987, 12.869504956113436, -0.190152569001582]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
