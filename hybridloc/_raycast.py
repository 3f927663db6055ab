"""Numba ray-casting kernels (grid DDA, Amanatides & Woo 1987) in cell units.

Called through :meth:`hybridloc.grid.OccupancyGrid.raycast`; coordinates here are in cells
(``(x - origin) / resolution``), ranges in cells. ``occ`` is (H, W) uint8, ``occ[iy, ix]``,
row 0 at the smallest y. Measured by ``benchmarks/bench_grid.py``.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np


@nb.njit(cache=True, inline="always")
def _ray(gx, gy, angle, tmax, occ):
    """One ray from cell-unit point (gx, gy) along ``angle``; non-finite input returns tmax."""
    if not (math.isfinite(gx) and math.isfinite(gy) and math.isfinite(angle)):
        return tmax
    return _cast(gx, gy, math.cos(angle), math.sin(angle), tmax, occ)


@nb.njit(cache=True, inline="always")
def _cast(gx, gy, dx, dy, tmax, occ):
    H, W = occ.shape
    # enter the map box [0, W] x [0, H] if the start is outside it
    t0 = 0.0
    t1 = tmax
    if not (0.0 <= gx < W and 0.0 <= gy < H):
        for lo_hi in range(2):
            p = gx if lo_hi == 0 else gy
            d = dx if lo_hi == 0 else dy
            hi = W if lo_hi == 0 else H
            if abs(d) < 1e-12:
                if p < 0.0 or p >= hi:
                    return tmax
            else:
                ta = (0.0 - p) / d
                tb = (hi - p) / d
                if ta > tb:
                    ta, tb = tb, ta
                t0 = max(t0, ta)
                t1 = min(t1, tb)
        if t0 > t1:
            return tmax
        t0 += 1e-9
    x = gx + dx * t0
    y = gy + dy * t0
    ix = int(math.floor(x))
    iy = int(math.floor(y))
    if ix < 0 or ix >= W or iy < 0 or iy >= H:
        return tmax
    if occ[iy, ix]:
        return t0
    step_x = 1 if dx > 0 else -1
    step_y = 1 if dy > 0 else -1
    inf = 1e300
    tdx = abs(1.0 / dx) if abs(dx) > 1e-12 else inf
    tdy = abs(1.0 / dy) if abs(dy) > 1e-12 else inf
    if abs(dx) > 1e-12:
        tx = t0 + ((ix + 1 - x) / dx if dx > 0 else (ix - x) / dx)
    else:
        tx = inf
    if abs(dy) > 1e-12:
        ty = t0 + ((iy + 1 - y) / dy if dy > 0 else (iy - y) / dy)
    else:
        ty = inf
    while True:
        if tx < ty:
            t = tx
            tx += tdx
            ix += step_x
        else:
            t = ty
            ty += tdy
            iy += step_y
        if t > tmax:
            return tmax
        if ix < 0 or ix >= W or iy < 0 or iy >= H:
            return tmax
        if occ[iy, ix]:
            return t


# Below this many rays the serial kernels run: on a busy 2-core machine an OpenMP region costs more than
# the work (one pose x 1150 beams: 21 ms parallel against 1 ms serial, measured by the simulator).
PARALLEL_MIN_RAYS = 20_000


@nb.njit(cache=True)
def cast_rays_serial(g, angles, tmax, occ):
    """Serial twin of :func:`cast_rays`."""
    out = np.empty(g.shape[0])
    for i in range(g.shape[0]):
        out[i] = _ray(g[i, 0], g[i, 1], angles[i], tmax, occ)
    return out


@nb.njit(cache=True)
def cast_fans_serial(g, theta, beams, tmax, occ):
    """Serial twin of :func:`cast_fans`."""
    out = np.empty((g.shape[0], beams.shape[0]))
    for i in range(g.shape[0]):
        for j in range(beams.shape[0]):
            out[i, j] = _ray(g[i, 0], g[i, 1], theta[i] + beams[j], tmax, occ)
    return out


@nb.njit(cache=True, parallel=True)
def cast_rays(g, angles, tmax, occ):
    """Rays from cell-unit points g (R, 2) along angles (R,): ranges (R,) in cells."""
    out = np.empty(g.shape[0])
    for i in nb.prange(g.shape[0]):
        out[i] = _ray(g[i, 0], g[i, 1], angles[i], tmax, occ)
    return out


@nb.njit(cache=True, parallel=True)
def cast_fans(g, theta, beams, tmax, occ):
    """Beam fans: from points g (N, 2) with headings theta (N,) and beam angles (B,): (N, B)."""
    out = np.empty((g.shape[0], beams.shape[0]))
    for i in nb.prange(g.shape[0]):
        for j in range(beams.shape[0]):
            out[i, j] = _ray(g[i, 0], g[i, 1], theta[i] + beams[j], tmax, occ)
    return out
