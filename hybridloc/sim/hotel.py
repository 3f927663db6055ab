"""The hotel: a 64 m corridor lined with 32 near-identical rooms and doors (like SusungHotel).

Single scans are geometrically ambiguous. Like a real hotel, each wing of four rooms is
colour-coded and each wall section between two doors has its own picture (:func:`hotel_decor`),
so the camera can tell places apart that the LiDAR cannot. :func:`hotel` returns (width (m),
height (m), the free interior boxes, the :class:`~hybridloc.sim.world.Appearance`).
"""

from __future__ import annotations

import numpy as np

from hybridloc.sim.builder import WorldBuilder
from hybridloc.sim.world import CEILING_M, Appearance

__all__ = ["hotel", "hotel_decor"]


def hotel(rng: np.random.Generator):
    """The hotel from ``rng``: (width_m, height_m, free interior boxes [(x0, y0, x1, y1)] in m, Appearance)."""
    b = WorldBuilder(rng)
    m = 0.5
    n_rooms, room_w, room_d, cor_w = 16, 4.0, 5.0, 2.4
    L = n_rooms * room_w  # 64 m
    lobby = 4.0
    X0, Y0 = m, m
    X1 = X0 + lobby + L
    ys0, ys1 = Y0, Y0 + room_d               # south rooms
    yc0, yc1 = ys1, ys1 + cor_w              # corridor
    yn0, yn1 = yc1, yc1 + room_d             # north rooms
    Y1 = yn1
    corridor = ("wainscot", (0.88, 0.84, 0.74), (0.42, 0.30, 0.22), 0.9)
    room_style = ("plain", (0.90, 0.88, 0.82), (0.6, 0.6, 0.6), 0.5)
    door_w = 1.1
    # outer shell: lobby at the west end is wider (elevators), window wall at the east end
    back_walls = [b.wall(X0, ys0, X1, ys0 + 0.15, room_style), b.wall(X0, Y1 - 0.15, X1, Y1, room_style)]
    b.wall(X0, ys0, X0 + 0.15, Y1, ("panels", (0.8, 0.78, 0.7), (0.55, 0.55, 0.6), 1.4))  # elevators
    b.add("wall", "box", (X1 - 0.15, yc0 - 0.3, X1, yc1 + 0.3), CEILING_M, "panels", (0.7, 0.8, 0.9),
          (0.5, 0.7, 0.95), 0.8)  # window at the corridor end
    b.wall(X1 - 0.15, ys0, X1, yc0 - 0.3, room_style)
    b.wall(X1 - 0.15, yc1 + 0.3, X1, Y1, room_style)
    # lobby side walls (the lobby spans the full depth at the west end)
    xr0 = X0 + lobby
    b.add("counter", "box", (X0 + 0.6, ys0 + 0.8, X0 + 1.3, ys0 + 3.0), 1.1, "wood", (0.4, 0.25, 0.15),
          (0.3, 0.2, 0.1), 0.8, top=(0.25, 0.2, 0.15))
    b.add("plant", "circle", (X0 + 1.0, Y1 - 1.0, 0.3), 1.4, "wood", (0.15, 0.45, 0.15), (0.1, 0.3, 0.1), 0.2,
          top=(0.2, 0.55, 0.2))
    b.add("obstacle", "box", (X0 + 2.2, Y1 - 0.8, X0 + 3.6, Y1 - 0.3), 0.45, "plain", (0.5, 0.2, 0.2),
          (0.3, 0.1, 0.1), 0.3)  # a sofa
    door_off = 0.5
    corridor_walls = []
    open_rooms = {(side, k) for side in (0, 1) for k in range(n_rooms) if (k + side) % 3 == 0}
    for side in (0, 1):
        wall_y = yc0 if side == 0 else yc1
        ya, yb = (ys0, ys1) if side == 0 else (yn0, yn1)
        gaps = []
        for k in range(n_rooms):
            rx0 = xr0 + k * room_w
            d0 = rx0 + door_off
            gaps.append((d0, d0 + door_w))
            # dividing wall between rooms
            if k > 0:
                b.wall(rx0 - 0.075, ya, rx0 + 0.075, yb, room_style)
            elif k == 0:
                b.wall(rx0 - 0.075, ya, rx0 + 0.075, yb, corridor)
            if (side, k) not in open_rooms:
                # a closed door, recessed 0.1 m into the room
                yd = wall_y - 0.1 if side == 0 else wall_y + 0.1
                b.add("door", "box", (d0, yd - 0.03, d0 + door_w, yd + 0.03), CEILING_M, "door",
                      (0.88, 0.84, 0.74), b.jitter((0.45, 0.28, 0.15), 0.01), door_w)
                # door jambs close the recess
                for jx in (d0 - 0.05, d0 + door_w):
                    lo, hi = sorted((wall_y, yd))
                    b.add("wall", "box", (jx, lo, jx + 0.05, hi), CEILING_M, "plain", (0.88, 0.84, 0.74),
                          (0.6, 0.6, 0.6), 0.5)
            # identical furniture in every room, jittered by a few centimetres (near-identical)
            j = lambda: rng.uniform(-0.03, 0.03)  # noqa: E731
            far = ya + 0.15 if side == 0 else yb - 0.15
            sgn = 1 if side == 0 else -1
            bed_x0 = rx0 + 1.9 + j()
            b.add("bed", "box", (bed_x0, min(far, far + sgn * 2.1), bed_x0 + 1.6, max(far, far + sgn * 2.1)), 0.6,
                  "plain", (0.95, 0.95, 0.95), (0.8, 0.8, 0.85), 0.5, top=(0.92, 0.92, 0.96))
            ns_x = rx0 + 3.55 + j()
            b.add("nightstand", "box", (ns_x, min(far, far + sgn * 0.45), ns_x + 0.4, max(far, far + sgn * 0.45)),
                  0.55, "wood", (0.45, 0.3, 0.2), (0.3, 0.2, 0.1), 0.3)
            dy = far + sgn * (room_d - 2.0) + j()
            b.add("desk", "box", (rx0 + 3.2 + j(), min(dy, dy + sgn * 1.3), rx0 + 3.8, max(dy, dy + sgn * 1.3)),
                  0.75, "wood", (0.45, 0.3, 0.2), (0.3, 0.2, 0.1), 0.5, top=(0.5, 0.35, 0.25))
            wy = wall_y - sgn * 0.25
            b.add("wardrobe", "box", (rx0 + 2.4 + j(), min(wy, wy - sgn * 0.6), rx0 + 3.6, max(wy, wy - sgn * 0.6)),
                  2.0, "wood", (0.55, 0.4, 0.28), (0.4, 0.28, 0.2), 0.6)
        corridor_walls.append(b.wall_with_gaps(xr0, wall_y, X1 - 0.15, wall_y, gaps, corridor))
    # lobby/corridor partition: the lobby opens onto the corridor only
    b.wall_with_gaps(xr0, ys0, xr0, Y1, [(yc0 - 0.8, yc1 + 0.8)], corridor)
    # regularly spaced corridor fixtures (fire extinguisher cabinets) on the south wall
    for k in range(0, n_rooms, 2):
        fx = xr0 + k * room_w + 2.6
        b.add("fixture", "box", (fx, yc0, fx + 0.3, yc0 + 0.12), 1.2, "plain", (0.8, 0.1, 0.1), (0.5, 0.1, 0.1), 0.3)
    hotel_decor(b, corridor_walls, back_walls, [xr0 + k * room_w for k in range(n_rooms + 1)], rng.spawn(1)[0])
    app = Appearance("hotel", 0, "elements", b.els,
                     {"color_a": [0.45, 0.15, 0.18], "color_b": [0.38, 0.12, 0.15], "tile_m": 1.0},
                     {"color": [0.93, 0.92, 0.88], "height_m": CEILING_M, "light_color": [1.0, 0.95, 0.85],
                      "light_period_m": 4.0})
    return X1 + m, Y1 + m, [(X0, Y0, X1, Y1)], app


# wing colours (corridor walls and the rooms' back walls) and poster hues of the hotel's decor
_HOTEL_WING_PAINT = ((0.80, 0.50, 0.40), (0.45, 0.60, 0.85), (0.50, 0.75, 0.50), (0.85, 0.75, 0.40))
_HOTEL_ROOMS_PER_WING = 4
_HOTEL_POSTER_HUES = 8


def hotel_decor(b: WorldBuilder, corridor_walls, back_walls, room_x, rng: np.random.Generator) -> None:
    """Decorate the hotel like a real one: each wing of four rooms is colour-coded (its corridor walls
    and the back walls of its rooms), and every wall section between two doors carries a framed
    picture of its own colour.

    Only the look changes. The corridor walls keep their geometry, and each long back wall is split
    at the room boundaries (multiples of the grid resolution) into pieces whose union rasterizes to
    the same cells, so the occupancy grid, and with it the scan aliasing the hotel exists for, is
    exactly that of plain walls. A full 12 m scan in the corridor repeats every 24 m (the period of
    open doors and corridor fixtures), always in another wing; inside a room, or with the view
    blocked, scans alias every 4 m (the room pitch), where only the pictures differ. The camera can
    tell these places apart, the LiDAR cannot.
    All decor draws (picture hues from ``rng``, a child stream; paint jitter from the builder's
    generator) come after the last geometry draw, so the geometry is the same as without the decor.
    """
    import colorsys
    from dataclasses import replace

    def paint(wing):
        return b.jitter(_HOTEL_WING_PAINT[wing % len(_HOTEL_WING_PAINT)], 0.02)

    for side, segments in enumerate(corridor_walls):
        # segments[0] is the short piece before the first door; segments[k + 1] follows door k
        for k, e in enumerate(segments[1:]):
            if k % _HOTEL_POSTER_HUES == 0:
                hues = rng.permutation(_HOTEL_POSTER_HUES)
            hue = (hues[k % _HOTEL_POSTER_HUES] + 0.5 * side) / _HOTEL_POSTER_HUES
            poster = colorsys.hsv_to_rgb(hue % 1.0, 0.75, rng.uniform(0.55, 0.8))
            length = float(abs(e.geom[2] - e.geom[0]))
            b.els[e.id - 1] = replace(e, texture="panels", color_a=paint(k // _HOTEL_ROOMS_PER_WING),
                                      color_b=tuple(float(c) for c in poster), scale_m=length)
    for e in back_walls:
        x0, y0, x1, y1 = e.geom
        assert abs(room_x[-1] - x1) < 1e-9, "the rooms end where the back wall ends"
        b.els[e.id - 1] = replace(e, geom=(x0, y0, float(room_x[0]), y1))  # the lobby's piece keeps its look
        for k, (a, c) in enumerate(zip(room_x[:-1], room_x[1:])):
            b.add("wall", "box", (a, y0, c, y1), e.height_m, "plain", paint(k // _HOTEL_ROOMS_PER_WING),
                  e.color_b, e.scale_m, top=e.top)
