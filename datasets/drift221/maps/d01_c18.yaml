# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c18.png"
mode: raw
resolution: 0.25
origin: [-7.148700440876173, 9.204437794600945, -0.11890049348120386]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
