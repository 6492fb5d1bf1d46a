# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c39.png"
mode: raw
resolution: 0.25
origin: [-21.549692798886863, 30.019831160294913, -0.3166337207590582]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
