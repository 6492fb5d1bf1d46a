# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c14.png"
mode: raw
resolution: 0.25
origin: [-1.7085984450340752, 0.22144054948948644, -0.0009695516900081434]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
