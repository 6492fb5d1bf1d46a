# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c18.png"
mode: raw
resolution: 0.25
origin: [-13.232408351394682, 18.938561137940777, -0.26860237046121616]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
