# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c19.png"
mode: raw
resolution: 0.25
origin: [-6.902152183155637, 5.4112591577141815, -0.09598874058755144]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
