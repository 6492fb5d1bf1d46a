# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c18.png"
mode: raw
resolution: 0.25
origin: [-6.31120338424601, 4.970038827904428, -0.08860237046121607]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
