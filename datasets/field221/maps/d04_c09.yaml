# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d04_c09.png"
mode: raw
resolution: 0.25
origin: [-0.823915160723084, 1.9930735637096526, -0.02003602633463948]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
