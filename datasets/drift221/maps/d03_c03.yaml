# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c03.png"
mode: raw
resolution: 0.25
origin: [3.6406231588101723, -0.08221319557514317, 0.05843113336366768]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
