# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c20.png"
mode: raw
resolution: 0.25
origin: [-6.0018346876077375, 5.186490941539707, -0.09194436622516182]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
