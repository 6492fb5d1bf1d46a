# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c19.png"
mode: raw
resolution: 0.25
origin: [17.33241381869333, -14.000914543461226, 0.2421013804843235]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
