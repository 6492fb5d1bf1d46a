# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c12.png"
mode: raw
resolution: 0.25
origin: [-7.17965467512582, 9.063455477866277, -0.16297751747507463]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
