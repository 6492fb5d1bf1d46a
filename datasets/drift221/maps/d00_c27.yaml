# written by hyposcope; see docs/formats.md, "ROS maps"
image: "d00_c27.png"
mode: raw
resolution: 0.25
origin: [-7.24281735729973, 17.326581706118684, -0.23547587641696463]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
hyposcope_raw_costs: 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100
