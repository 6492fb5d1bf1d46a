# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c13.png"
mode: raw
resolution: 0.25
origin: [-11.664994866840809, 5.0226429045403185, -0.13963758720049685]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
