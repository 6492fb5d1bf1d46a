# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c26.png"
mode: raw
resolution: 0.25
origin: [4.823557656426967, -2.7576249255324794, 0.04328200143928278]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
