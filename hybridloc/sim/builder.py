"""Building a world element by element: a builder holding the generator, and the wall styles.

Every draw of a built-in world goes through the builder's generator in program order, so a world
is a pure function of its seed.
"""

from __future__ import annotations

import numpy as np

from hybridloc.sim.world import CEILING_M, Element

__all__ = ["WorldBuilder", "WALL_STYLES", "outer_walls"]


class WorldBuilder:
    """Adds elements with ids 1, 2, ... and draws their looks from ``rng``."""

    def __init__(self, rng: np.random.Generator):
        self.rng = rng
        self.els: list[Element] = []

    def add(self, kind, shape, geom, height, texture="plain", ca=(0.8, 0.8, 0.8), cb=(0.5, 0.5, 0.5), scale=0.5,
            top=None) -> Element:
        e = Element(len(self.els) + 1, kind, shape, tuple(float(g) for g in geom), float(height), texture,
                    tuple(float(c) for c in ca), tuple(float(c) for c in cb), float(scale),
                    tuple(float(c) for c in (top if top is not None else np.clip(np.asarray(ca) * 1.1, 0, 1))))
        self.els.append(e)
        return e

    def jitter(self, c, amount=0.06):
        return tuple(np.clip(np.asarray(c) + self.rng.uniform(-amount, amount, 3), 0.02, 0.98))

    def wall(self, x0, y0, x1, y1, style=None, height=CEILING_M):
        rng = self.rng
        style = style or WALL_STYLES[int(rng.integers(len(WALL_STYLES)))]
        tex, ca, cb, scale = style
        return self.add("wall", "box", (x0, y0, x1, y1), height, tex, self.jitter(ca, 0.04), self.jitter(cb, 0.04),
                        scale * rng.uniform(0.8, 1.25))

    def wall_with_gaps(self, x0, y0, x1, y1, gaps, style=None, thickness=0.15):
        """A straight wall from (x0, y0) to (x1, y1) (horizontal or vertical) with door gaps [(a, b)]."""
        horizontal = abs(y1 - y0) < abs(x1 - x0)
        lo, hi = (x0, x1) if horizontal else (y0, y1)
        cuts = sorted(gaps)
        segs, cur = [], lo
        for a, b in cuts:
            if a > cur:
                segs.append((cur, a))
            cur = max(cur, b)
        if cur < hi:
            segs.append((cur, hi))
        out = []
        for a, b in segs:
            if horizontal:
                out.append(self.wall(a, y0 - thickness / 2, b, y0 + thickness / 2, style))
            else:
                out.append(self.wall(x0 - thickness / 2, a, x0 + thickness / 2, b, style))
        return out


WALL_STYLES = [
    ("wainscot", (0.86, 0.82, 0.72), (0.45, 0.32, 0.22), 0.9),
    ("plain", (0.80, 0.84, 0.86), (0.6, 0.6, 0.6), 0.5),
    ("vstripes", (0.78, 0.70, 0.60), (0.70, 0.60, 0.50), 0.3),
    ("panels", (0.88, 0.88, 0.84), (0.25, 0.35, 0.55), 1.6),
    ("tiles", (0.85, 0.85, 0.88), (0.70, 0.75, 0.80), 0.3),
    ("brick", (0.62, 0.30, 0.22), (0.80, 0.78, 0.72), 0.5),
    ("plain", (0.72, 0.80, 0.70), (0.6, 0.6, 0.6), 0.5),
]


def outer_walls(b: WorldBuilder, x0, y0, x1, y1, t=0.15):
    for g in ((x0, y0, x1, y0 + t), (x0, y1 - t, x1, y1), (x0, y0, x0 + t, y1), (x1 - t, y0, x1, y1)):
        b.wall(*g)
