# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c18.png"
mode: raw
resolution: 0.25
origin: [-13.944918252457772, 5.296483663507669, -0.14367127012521033]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
