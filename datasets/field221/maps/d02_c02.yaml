# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c02.png"
mode: raw
resolution: 0.25
origin: [1.068583773264233, -0.9331593477657374, 0.03863026693648908]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
