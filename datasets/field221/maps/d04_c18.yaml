# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c18.png"
mode: raw
resolution: 0.25
origin: [3.9123559179571026, -1.147445101366647, 0.03632872987478967]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
