image: intel.pgm
mode: trinary
resolution: 0.05
origin:
- -20.900000000000002
- -24.25
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
