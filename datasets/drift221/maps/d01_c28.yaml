# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c28.png"
mode: raw
resolution: 0.25
origin: [-14.565754444314319, 23.61809357194425, -0.2369714122868496]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
