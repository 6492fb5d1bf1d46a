# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c18.png"
mode: raw
resolution: 0.25
origin: [-8.927491865466578, 11.129925334897582, -0.17116158177115134]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
