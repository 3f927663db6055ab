image: intel.pgm
mode: trinary
resolution: 0.05
origin:
- -21.0
- -25.6
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
