# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c28.png"
mode: raw
resolution: 0.25
origin: [22.31103612907008, -25.099483443328538, 0.3281437338296982]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
