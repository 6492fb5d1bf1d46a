# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c27.png"
mode: raw
resolution: 0.25
origin: [-14.376067755389029, 22.947633867773558, -0.23668374517708543]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
