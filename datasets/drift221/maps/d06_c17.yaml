# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c17.png"
mode: raw
resolution: 0.25
origin: [-12.864031546558301, 17.587792591601293, -0.2598468276293906]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
