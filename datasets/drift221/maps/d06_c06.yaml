# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c06.png"
mode: raw
resolution: 0.25
origin: [-4.616972910253736, 4.357649778740005, -0.11655306069631181]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
