# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c26.png"
mode: raw
resolution: 0.25
origin: [-22.65775043225039, 13.369565254366247, -0.2167179985607173]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
