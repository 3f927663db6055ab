image: aces.pgm
mode: trinary
resolution: 0.05
origin:
- -48.900000000000006
- -31.5
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
