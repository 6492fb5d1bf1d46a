# Anchors (&name) and aliases (*name) are resolved by yaml-cpp, as by map_server.
resolution: &half 0.5
origin: &pose [-1.5, 2.0, *half]
image: &img tiny.pgm
negate: &no 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
