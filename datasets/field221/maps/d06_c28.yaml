# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d06_c28.png"
mode: raw
resolution: 0.25
origin: [-6.0837710219464665, 5.3842100969982125, -0.07524899997144968]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
