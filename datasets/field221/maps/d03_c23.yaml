# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d03_c23.png"
mode: raw
resolution: 0.25
origin: [5.468285301477567, -4.6174109314953915, 0.06270567295759628]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
