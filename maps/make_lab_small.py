"""Regenerate maps/lab_small.{yaml,pgm}: a 12 x 8 m two-room lab at 0.05 m (hand-drawn geometry).

Run: python maps/make_lab_small.py
"""

from pathlib import Path

import numpy as np

from hybridloc.grid import OccupancyGrid

RES = 0.05
W, H = 240, 160  # cells: 12 m x 8 m


def box(d, x0, y0, x1, y1, v=100):
    d[int(round(y0 / RES)):int(round(y1 / RES)), int(round(x0 / RES)):int(round(x1 / RES))] = v


def main():
    d = np.full((H, W), -1, dtype=np.int16)
    box(d, 0.5, 0.5, 11.5, 7.5, 0)  # free interior, unknown outside the walls
    for x0, y0, x1, y1 in [(0.5, 0.5, 11.5, 0.6), (0.5, 7.4, 11.5, 7.5), (0.5, 0.5, 0.6, 7.5),
                           (11.4, 0.5, 11.5, 7.5),       # outer walls
                           (6.0, 0.5, 6.1, 3.0), (6.0, 4.2, 6.1, 7.5),  # dividing wall with a door
                           (2.0, 2.0, 3.0, 3.0), (8.0, 5.0, 9.5, 5.6),  # a table and a bench
                           (3.5, 5.5, 3.8, 5.8), (9.0, 1.5, 9.3, 1.8)]:  # two pillars
        box(d, x0, y0, x1, y1)
    g = OccupancyGrid(d, RES, (-1.0, -2.0, 0.0), image="lab_small.pgm")
    out = g.save(Path(__file__).with_name("lab_small.yaml"))
    print(out, g.info())


if __name__ == "__main__":
    main()
