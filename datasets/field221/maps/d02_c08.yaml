# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d02_c08.png"
mode: raw
resolution: 0.25
origin: [-0.4804738736515466, -2.1618941078798857, 0.04639251537856141]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
