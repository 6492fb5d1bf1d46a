# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d01_c02.png"
mode: raw
resolution: 0.25
origin: [-0.5684393293202368, 0.7404390134362624, -0.001588589791047085]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
