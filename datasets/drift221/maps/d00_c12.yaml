# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c12.png"
mode: raw
resolution: 0.25
origin: [-5.79092693022154, 4.95348956339516, -0.09951719276546472]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
