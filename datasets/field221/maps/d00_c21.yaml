# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c21.png"
mode: raw
resolution: 0.25
origin: [-0.5837245111302025, -1.7946363562903942, 0.01984743099841804]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
