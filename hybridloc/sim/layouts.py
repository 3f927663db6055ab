"""The restaurant and the office: built-in worlds generated from a seed at 0.05 m resolution.

* ``restaurant`` — a 25 × 18 m hall with tables, chairs, counters and pillars (like TheGardenParty);
* ``office`` — 40 × 30 m of rooms, corridors, an open-plan area and clutter (like ETRI).

Each generator takes the world's generator and returns (width (m), height (m), the free interior
boxes, the :class:`~hybridloc.sim.world.Appearance`). The hotel is in :mod:`hybridloc.sim.hotel`.
"""

from __future__ import annotations

import math

import numpy as np

from hybridloc.sim.builder import WorldBuilder, outer_walls
from hybridloc.sim.world import CEILING_M, Appearance

__all__ = ["restaurant", "office"]


def restaurant(rng: np.random.Generator):
    """The restaurant from ``rng``: (width_m, height_m, free interior boxes [(x0, y0, x1, y1)] in m, Appearance)."""
    b = WorldBuilder(rng)
    m = 0.5  # unknown margin around the building
    X0, Y0, X1, Y1 = m, m, m + 25.0, m + 18.0
    outer_walls(b, X0, Y0, X1, Y1)
    wood = [(0.55, 0.36, 0.20), (0.42, 0.28, 0.16), (0.70, 0.52, 0.32), (0.30, 0.22, 0.15)]
    cloth = [(0.92, 0.92, 0.90), (0.75, 0.15, 0.15), (0.20, 0.35, 0.60), (0.85, 0.75, 0.45)]
    # kitchen counter and pass along the top wall, bar along the right wall
    b.add("counter", "box", (X0 + 1.0, Y1 - 1.05, X0 + 9.0, Y1 - 0.15), 1.05, "vstripes", (0.35, 0.35, 0.38),
          (0.25, 0.25, 0.28), 0.4, top=(0.75, 0.75, 0.72))
    b.add("counter", "box", (X1 - 1.0, Y0 + 6.0, X1 - 0.15, Y1 - 3.0), 1.1, "wood", (0.45, 0.25, 0.12),
          (0.3, 0.2, 0.1), 0.8, top=(0.2, 0.15, 0.1))
    b.add("cabinet", "box", (X0 + 11.0, Y1 - 0.75, X0 + 14.0, Y1 - 0.15), 2.0, "panels", (0.6, 0.6, 0.62),
          (0.3, 0.3, 0.3), 1.0)
    # pillars
    for px, py in ((X0 + 8.3, Y0 + 6.0), (X0 + 16.6, Y0 + 6.0), (X0 + 8.3, Y0 + 12.0), (X0 + 16.6, Y0 + 12.0)):
        b.add("pillar", "box", (px - 0.25, py - 0.25, px + 0.25, py + 0.25), CEILING_M, "tiles",
              b.jitter((0.9, 0.88, 0.8)), (0.6, 0.55, 0.5), 0.25)
    # a low planter wall splitting the hall
    b.add("planter", "box", (X0 + 3.0, Y0 + 8.9, X0 + 6.5, Y0 + 9.3), 0.9, "brick", (0.5, 0.3, 0.2),
          (0.3, 0.45, 0.2), 0.3, top=(0.2, 0.5, 0.15))
    # plants in corners
    for cx, cy in ((X0 + 0.6, Y0 + 0.6), (X1 - 0.6, Y0 + 0.6), (X0 + 0.6, Y1 - 1.8)):
        b.add("plant", "circle", (cx, cy, 0.3), 1.3, "wood", (0.15, 0.45, 0.15), (0.1, 0.3, 0.1), 0.2,
              top=(0.2, 0.55, 0.2))
    # tables with chairs in a jittered grid, avoiding pillars/counters
    xs = np.arange(X0 + 2.2, X1 - 2.0, 3.3)
    ys = np.arange(Y0 + 2.0, Y1 - 2.4, 3.0)
    keep_out = [(X0 + 8.3, Y0 + 6.0), (X0 + 16.6, Y0 + 6.0), (X0 + 8.3, Y0 + 12.0), (X0 + 16.6, Y0 + 12.0),
                (X0 + 4.75, Y0 + 9.1)]
    for tx in xs:
        for ty in ys:
            cx, cy = tx + rng.uniform(-0.2, 0.2), ty + rng.uniform(-0.2, 0.2)
            if any(abs(cx - kx) < 1.6 and abs(cy - ky) < 1.5 for kx, ky in keep_out):
                continue
            if cx > X1 - 3.0 and Y0 + 5.0 < cy < Y1 - 2.0:  # the bar
                continue
            if rng.random() < 0.1:
                continue  # an empty spot
            kind = rng.choice(["rect", "square", "round"], p=[0.4, 0.3, 0.3])
            ca = wood[int(rng.integers(len(wood)))]
            cl = cloth[int(rng.integers(len(cloth)))]
            chair_c = b.jitter(wood[int(rng.integers(len(wood)))], 0.05)
            if kind == "round":
                r = rng.uniform(0.4, 0.55)
                b.add("table", "circle", (cx, cy, r), 0.75, "wood", ca, ca, 0.6, top=cl)
                seats = [(cx + (r + 0.3) * math.cos(a), cy + (r + 0.3) * math.sin(a))
                         for a in np.linspace(0, 2 * np.pi, 4, endpoint=False) + rng.uniform(0, 0.5)]
            else:
                hw, hh = (0.6, 0.4) if kind == "rect" else (0.4, 0.4)
                if kind == "rect" and rng.random() < 0.5:
                    hw, hh = hh, hw
                b.add("table", "box", (cx - hw, cy - hh, cx + hw, cy + hh), 0.75, "wood", ca, ca, 0.6, top=cl)
                seats = [(cx - hw - 0.3, cy), (cx + hw + 0.3, cy), (cx, cy - hh - 0.3), (cx, cy + hh + 0.3)]
            for sx, sy in seats:
                if rng.random() < 0.2:
                    continue
                s = 0.21
                b.add("chair", "box", (sx - s, sy - s, sx + s, sy + s), 0.9, "wood", chair_c, chair_c, 0.3)
    app = Appearance("restaurant", 0, "elements", b.els,
                     {"color_a": [0.55, 0.42, 0.30], "color_b": [0.48, 0.36, 0.25], "tile_m": 0.5},
                     {"color": [0.9, 0.88, 0.82], "height_m": CEILING_M, "light_color": [1.0, 0.95, 0.8],
                      "light_period_m": 3.0})
    return m * 2 + 25.0, m * 2 + 18.0, [(X0, Y0, X1, Y1)], app


def _furnish_room(b: WorldBuilder, x0, y0, x1, y1, rng, door_spans):
    """Office clutter: desks with chairs along walls, cabinets, plants, boxes; keeps door areas clear."""
    def clear(cx, cy, hx, hy):
        for dx0, dy0, dx1, dy1 in door_spans:
            if cx + hx > dx0 - 1.0 and cx - hx < dx1 + 1.0 and cy + hy > dy0 - 1.0 and cy - hy < dy1 + 1.0:
                return False
        return True

    w, h = x1 - x0, y1 - y0
    desk_c = b.jitter((0.75, 0.70, 0.62), 0.08)
    n_desks = int(rng.integers(1, max(2, int(w * h / 10)) + 1))
    for _ in range(n_desks):
        horiz = rng.random() < 0.5
        dw, dh = (1.4, 0.7) if horiz else (0.7, 1.4)
        side = int(rng.integers(4))
        if side == 0:
            cx, cy = rng.uniform(x0 + dw / 2 + 0.1, x1 - dw / 2 - 0.1), y0 + dh / 2 + 0.1
        elif side == 1:
            cx, cy = rng.uniform(x0 + dw / 2 + 0.1, x1 - dw / 2 - 0.1), y1 - dh / 2 - 0.1
        elif side == 2:
            cx, cy = x0 + dw / 2 + 0.1, rng.uniform(y0 + dh / 2 + 0.1, y1 - dh / 2 - 0.1)
        else:
            cx, cy = x1 - dw / 2 - 0.1, rng.uniform(y0 + dh / 2 + 0.1, y1 - dh / 2 - 0.1)
        if not clear(cx, cy, dw / 2 + 0.6, dh / 2 + 0.6) or any(
                e.kind in ("desk", "cabinet") and _overlap(e.geom, (cx - dw / 2 - 0.9, cy - dh / 2 - 0.9,
                                                                    cx + dw / 2 + 0.9, cy + dh / 2 + 0.9))
                for e in b.els[-12:]):
            continue
        b.add("desk", "box", (cx - dw / 2, cy - dh / 2, cx + dw / 2, cy + dh / 2), 0.75, "wood", desk_c,
              desk_c, 0.7, top=(0.85, 0.82, 0.75))
        # chair in front of the desk, toward the room centre
        vx, vy = (x0 + x1) / 2 - cx, (y0 + y1) / 2 - cy
        if horiz:
            sx, sy = cx, cy + math.copysign(dh / 2 + 0.35, vy)
        else:
            sx, sy = cx + math.copysign(dw / 2 + 0.35, vx), cy
        if x0 + 0.3 < sx < x1 - 0.3 and y0 + 0.3 < sy < y1 - 0.3:
            b.add("chair", "box", (sx - 0.22, sy - 0.22, sx + 0.22, sy + 0.22), 1.0, "plain",
                  b.jitter((0.15, 0.15, 0.2), 0.05), (0.1, 0.1, 0.1), 0.3)
    for _ in range(int(rng.integers(0, 3))):
        cw, ch = (1.2, 0.45) if rng.random() < 0.5 else (0.45, 1.2)
        cx, cy = rng.uniform(x0 + cw / 2 + 0.1, x1 - cw / 2 - 0.1), rng.uniform(y0 + ch / 2 + 0.1, y1 - ch / 2 - 0.1)
        # push against the nearest wall
        d = [cx - x0, x1 - cx, cy - y0, y1 - cy]
        k = int(np.argmin(d))
        cx = [x0 + cw / 2 + 0.08, x1 - cw / 2 - 0.08, cx, cx][k]
        cy = [cy, cy, y0 + ch / 2 + 0.08, y1 - ch / 2 - 0.08][k]
        if clear(cx, cy, cw / 2 + 0.5, ch / 2 + 0.5) and not any(
                _overlap(e.geom, (cx - cw / 2 - 0.9, cy - ch / 2 - 0.9, cx + cw / 2 + 0.9, cy + ch / 2 + 0.9))
                for e in b.els[-12:] if e.shape == "box" and e.kind != "wall"):
            b.add("cabinet", "box", (cx - cw / 2, cy - ch / 2, cx + cw / 2, cy + ch / 2), rng.uniform(1.2, 2.0),
                  "panels", b.jitter((0.55, 0.58, 0.62), 0.1), (0.3, 0.3, 0.32), 0.6)
    if rng.random() < 0.6:
        cx, cy = x0 + 0.45, y1 - 0.45
        if clear(cx, cy, 0.3, 0.3):
            b.add("plant", "circle", (cx, cy, 0.25), 1.2, "wood", (0.2, 0.5, 0.2), (0.1, 0.3, 0.1), 0.2,
                  top=(0.25, 0.6, 0.2))


def _overlap(a, b):
    if len(a) != 4:
        return False
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def office(rng: np.random.Generator):
    """The office from ``rng``: (width_m, height_m, free interior boxes [(x0, y0, x1, y1)] in m, Appearance)."""
    b = WorldBuilder(rng)
    m = 0.5
    X0, Y0, X1, Y1 = m, m, m + 40.0, m + 30.0
    outer_walls(b, X0, Y0, X1, Y1)
    cy0, cy1 = Y0 + 13.5, Y0 + 15.8  # main corridor (horizontal)
    cx0, cx1 = X0 + 19.0, X0 + 21.3  # cross corridor (vertical)
    corridor_style = ("wainscot", (0.85, 0.85, 0.80), (0.35, 0.40, 0.45), 1.0)
    door = 1.2
    door_gaps: list[tuple[float, float]] = []

    def room_row(xa, xb, ya, yb, corridor_y, rng_widths, open_plan=False):
        """Rooms between xa..xb, ya..yb; doors in the wall at corridor_y."""
        xs = [xa]
        while xs[-1] < xb - 1e-6:
            w = rng.uniform(*rng_widths)
            xs.append(min(xb, xs[-1] + w) if xb - (xs[-1] + w) > 3.0 else xb)
        gaps = []
        for a, c in zip(xs[:-1], xs[1:]):
            if open_plan:
                gaps.append((a + 1.0, a + 3.2))
            else:
                d0 = rng.uniform(a + 0.5, c - door - 0.5)
                gaps.append((d0, d0 + door))
        door_gaps.extend(gaps if not open_plan else gaps[:2])
        b.wall_with_gaps(xa, corridor_y, xb, corridor_y, gaps if not open_plan else gaps[:2], corridor_style)
        if not open_plan:
            for xw in xs[1:-1]:
                # an internal door between neighbours now and then
                g = []
                if rng.random() < 0.35:
                    d0 = rng.uniform(min(ya, yb) + 1.0, max(ya, yb) - door - 1.0)
                    g = [(d0, d0 + door)]
                b.wall_with_gaps(xw, min(ya, yb), xw, max(ya, yb), g)
        for (a, c), gap in zip(zip(xs[:-1], xs[1:]), gaps):
            lo, hi = min(ya, yb) + 0.1, max(ya, yb) - 0.1
            dspan = (gap[0], corridor_y - 0.5, gap[1], corridor_y + 0.5)
            if open_plan:
                _open_plan(b, a + 0.1, lo, c - 0.1, hi, rng, [dspan])
            else:
                _furnish_room(b, a + 0.1, lo, c - 0.1, hi, rng, [dspan])

    room_row(X0 + 0.15, cx0, Y0 + 0.15, cy0, cy0, (4.0, 6.5))                 # bottom left: offices
    room_row(cx1, X1 - 0.15, Y0 + 0.15, cy0, cy0, (8.0, 10.0), open_plan=True)  # bottom right: open plan
    room_row(X0 + 0.15, cx0, cy1, Y1 - 0.15, cy1, (5.0, 9.0))                   # top left: meeting rooms
    room_row(cx1, X1 - 0.15, cy1, Y1 - 0.15, cy1, (4.0, 6.0))                   # top right: offices
    # the cross corridor walls with openings to the main corridor
    b.wall_with_gaps(cx0, Y0 + 0.15, cx0, cy0, [(Y0 + 4.0, Y0 + 5.5)], corridor_style)
    b.wall_with_gaps(cx1, Y0 + 0.15, cx1, cy0, [(Y0 + 9.0, Y0 + 10.6)], corridor_style)
    b.wall_with_gaps(cx0, cy1, cx0, Y1 - 0.15, [(Y1 - 5.0, Y1 - 3.6)], corridor_style)
    b.wall_with_gaps(cx1, cy1, cx1, Y1 - 0.15, [], corridor_style)
    # corridor clutter: benches, a water cooler, bins
    for _ in range(5):
        x = rng.uniform(X0 + 1.0, X1 - 2.0)
        if cx0 - 1.5 < x < cx1 + 1.5 or any(a - 1.5 < x < b_ + 0.5 for a, b_ in door_gaps):
            continue
        y = cy0 + 0.32 if rng.random() < 0.5 else cy1 - 0.32
        b.add("obstacle", "box", (x, y - 0.2, x + rng.uniform(0.4, 1.2), y + 0.2), rng.uniform(0.4, 1.1),
              "plain", b.jitter((0.4, 0.5, 0.7), 0.15), (0.2, 0.2, 0.2), 0.3)
    app = Appearance("office", 0, "elements", b.els,
                     {"color_a": [0.45, 0.47, 0.50], "color_b": [0.40, 0.42, 0.46], "tile_m": 0.6},
                     {"color": [0.92, 0.92, 0.92], "height_m": CEILING_M, "light_color": [1.0, 1.0, 1.0],
                      "light_period_m": 2.4})
    return m * 2 + 40.0, m * 2 + 30.0, [(X0, Y0, X1, Y1)], app


def _open_plan(b: WorldBuilder, x0, y0, x1, y1, rng, door_spans):
    """Clusters of four desks with chairs, on a grid with aisles."""
    desk_c = (0.82, 0.80, 0.76)
    for cx in np.arange(x0 + 2.4, x1 - 2.0, 3.6):
        for cy in np.arange(y0 + 2.0, y1 - 1.8, 3.4):
            if any(cx + 1.6 > d[0] - 1.0 and cx - 1.6 < d[2] + 1.0 and cy + 1.6 > d[1] - 1.0 and cy - 1.6 < d[3] + 1.0
                   for d in door_spans):
                continue
            if rng.random() < 0.15:
                continue
            b.add("desk", "box", (cx - 1.4, cy - 0.7, cx + 1.4, cy + 0.7), 0.75, "wood", desk_c, desk_c, 0.7,
                  top=(0.9, 0.9, 0.88))
            b.add("divider", "box", (cx - 1.4, cy - 0.03, cx + 1.4, cy + 0.03), 1.25, "plain",
                  b.jitter((0.3, 0.45, 0.6), 0.1), (0.2, 0.2, 0.2), 0.3)
            for sx in (cx - 0.7, cx + 0.7):
                for sy in (cy - 1.05, cy + 1.05):
                    if rng.random() < 0.8:
                        o = rng.uniform(-0.1, 0.1)
                        b.add("chair", "box", (sx - 0.22 + o, sy - 0.22, sx + 0.22 + o, sy + 0.22), 1.0, "plain",
                              (0.12, 0.12, 0.15), (0.1, 0.1, 0.1), 0.3)
