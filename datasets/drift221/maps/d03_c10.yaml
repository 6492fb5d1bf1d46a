# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c10.png"
mode: raw
resolution: 0.25
origin: [8.432417849155925, -5.291401373503241, 0.1334827189401155]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
