# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c16.png"
mode: raw
resolution: 0.25
origin: [-0.47080669122084273, -0.45031931355775706, 0.013614603705338405]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
