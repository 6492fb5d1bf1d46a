# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c11.png"
mode: raw
resolution: 0.25
origin: [-7.082913828926085, 8.262148502003747, -0.16312122975027243]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
