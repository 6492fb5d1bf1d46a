free_thresh: 0.196
image: tiny.pgm
mode: trinary
negate: 0
occupied_thresh: 0.65
origin:
- -1.5
- 2.0
- 0.5
resolution: 0.5
