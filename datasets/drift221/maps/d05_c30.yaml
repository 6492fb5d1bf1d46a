# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d05_c30.png"
mode: raw
resolution: 0.25
origin: [-7.25925497162406, 28.056038661255762, -0.29077706309437523]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
