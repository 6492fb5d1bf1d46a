# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c28.png"
mode: raw
resolution: 0.25
origin: [-0.28061713328275717, -5.230019043115114, 0.047333102267609686]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
