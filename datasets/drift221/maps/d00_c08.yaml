# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c08.png"
mode: raw
resolution: 0.25
origin: [-4.154677364140218, 3.3286212561726267, -0.07734840992368898]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
