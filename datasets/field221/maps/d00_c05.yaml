# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c05.png"
mode: raw
resolution: 0.25
origin: [1.2532124562968854, -0.20075301335051693, 0.02903360544787865]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
