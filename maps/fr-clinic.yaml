image: fr-clinic.png
mode: trinary
resolution: 0.05
origin:
- -30.900000000000002
- -152.15
- 0.0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
