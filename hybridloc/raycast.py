"""The one grid walk (Amanatides & Woo 1987) and the ray-casting kernels built on it.

Everything here is in cell units: a point is ``(x_m - origin_m) / resolution_m``, a distance is in
cells, and cell ``(ix, iy)`` covers ``[ix, ix + 1) x [iy, iy + 1)``. ``occ`` is an (H, W) uint8
raster indexed ``occ[iy, ix]``, row 0 at the smallest y.

The walk follows a ray ``(x + t dx, y + t dy)``, ``(dx, dy)`` a unit vector, cell by cell:
:func:`walk_start` gives the state in the start cell, :func:`walk_step` moves into the next cell
and gives the distance ``t`` at which the ray crosses into it ("A Fast Voxel Traversal Algorithm
for Ray Tracing", Amanatides & Woo 1987: ``tMaxX``/``tDeltaX`` are ``t_next_x``/``t_delta_x``).
Where the ray meets a corner (both crossings at the same ``t``) it steps in y. A direction
component with ``|d| <= 1e-12`` counts as zero: the ray never crosses that axis. Three users hold
the walk: ray casting (here), log-odds mapping (:mod:`hybridloc.mapping`) and the camera's column
walk (:mod:`hybridloc.sim.render`).

Each kernel has a NumPy reference beside it (``*_reference``), held to it bit for bit by
``tests/test_raycast.py``. Throughput: ``hybridloc bench grid``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba as nb
import numpy as np

from hybridloc.threadchoice import ThreadChoice

__all__ = ["PARALLEL_MIN_RAYS", "RAY_THREADS", "FAN_THREADS",
           "Walk", "walk_start", "walk_step", "walk_cells", "walk_reference", "enter_box",
           "cast", "cast_rays", "cast_fans", "cast_rays_serial", "cast_rays_parallel", "cast_fans_serial",
           "cast_fans_parallel", "cast_rays_reference", "cast_fans_reference"]

ZERO_DIR = 1e-12  # |dx| or |dy| at or below this: the ray runs parallel to that axis
FAR = 1e300  # t_next / t_delta of an axis the ray never crosses
ENTRY_NUDGE = 1e-9  # a ray entering the map from outside starts this far (cells) past the boundary

# Below this many rays the serial kernels run: on a busy 2-core machine an OpenMP region costs more than
# the work (one pose x 1150 beams: 21 ms parallel against 1 ms serial, measured by the simulator). From
# there on the serial or the parallel build is chosen per size by timing both (RAY_THREADS for cast_rays,
# FAN_THREADS for cast_fans: two kernels, two records; each ray is computed the same way in both builds, so
# the ranges are the same bit for bit).
PARALLEL_MIN_RAYS = 20_000
RAY_THREADS = ThreadChoice("ray casting (rays)", floor=PARALLEL_MIN_RAYS)
FAN_THREADS = ThreadChoice("ray casting (fans)", floor=PARALLEL_MIN_RAYS)


class Walk(NamedTuple):
    """State of the grid walk: the current cell and the distances (cells) to the next boundaries."""

    ix: int
    iy: int
    step_x: int  # +1 or -1
    step_y: int
    t_next_x: float  # distance along the ray at which it crosses the next x boundary (tMaxX)
    t_next_y: float
    t_delta_x: float  # distance between two x boundaries along the ray (tDeltaX)
    t_delta_y: float


@nb.njit(cache=True, inline="always")
def walk_start(x, y, dx, dy, t0):
    """The walk in the cell of point (x, y) (cells), reached at distance ``t0`` along unit (dx, dy)."""
    ix = int(math.floor(x))
    iy = int(math.floor(y))
    step_x = 1 if dx > 0 else -1
    step_y = 1 if dy > 0 else -1
    tdx = abs(1.0 / dx) if abs(dx) > ZERO_DIR else FAR
    tdy = abs(1.0 / dy) if abs(dy) > ZERO_DIR else FAR
    if abs(dx) > ZERO_DIR:
        tx = t0 + ((ix + 1 - x) / dx if dx > 0 else (ix - x) / dx)
    else:
        tx = FAR
    if abs(dy) > ZERO_DIR:
        ty = t0 + ((iy + 1 - y) / dy if dy > 0 else (iy - y) / dy)
    else:
        ty = FAR
    return Walk(ix, iy, step_x, step_y, tx, ty, tdx, tdy)


@nb.njit(cache=True, inline="always")
def walk_step(w):
    """Advance into the next cell: (the new Walk, distance t of the crossing, side 0 = x / 1 = y boundary)."""
    if w.t_next_x < w.t_next_y:
        return (Walk(w.ix + w.step_x, w.iy, w.step_x, w.step_y, w.t_next_x + w.t_delta_x, w.t_next_y,
                     w.t_delta_x, w.t_delta_y), w.t_next_x, 0)
    return (Walk(w.ix, w.iy + w.step_y, w.step_x, w.step_y, w.t_next_x, w.t_next_y + w.t_delta_y,
                 w.t_delta_x, w.t_delta_y), w.t_next_y, 1)


@nb.njit(cache=True)
def walk_cells(x, y, dx, dy, t0, t_max):
    """The start cell and every crossing with t <= t_max: t (K,), ix (K,), iy (K,), side (K,) (-1 at the start).

    (x, y) is reached at distance t0; t_max must be finite (it sizes the output).
    """
    n = int(max(t_max - t0, 0.0) * (abs(dx) + abs(dy))) + 4
    t = np.empty(n)
    ix = np.empty(n, np.int64)
    iy = np.empty(n, np.int64)
    side = np.empty(n, np.int64)
    w = walk_start(x, y, dx, dy, t0)
    t[0], ix[0], iy[0], side[0] = t0, w.ix, w.iy, -1
    k = 1
    while k < n:
        w, tk, s = walk_step(w)
        if tk > t_max:
            break
        t[k], ix[k], iy[k], side[k] = tk, w.ix, w.iy, s
        k += 1
    return t[:k], ix[:k], iy[:k], side[:k]


def _axis_crossings(p, d, t0, t_max):
    """Crossing distances (n,) of one axis's cell boundaries up to t_max, accumulated as the walk does."""
    if abs(d) <= ZERO_DIR:
        return np.zeros(0)
    i = math.floor(p)
    first = t0 + ((i + 1 - p) / d if d > 0 else (i - p) / d)
    delta = abs(1.0 / d)
    n = max(0, int((t_max - first) / delta) + 2)
    ts = np.cumsum(np.concatenate([[first], np.full(n, delta)]))  # sequential sums, like t_next += t_delta
    return ts[ts <= t_max]


def walk_reference(x, y, dx, dy, t0, t_max):
    """NumPy reference of :func:`walk_cells`: the x and y boundary crossings merged in order (y first on a tie)."""
    tx = _axis_crossings(x, dx, t0, t_max)
    ty = _axis_crossings(y, dy, t0, t_max)
    ts = np.concatenate([ty, tx])
    is_x = np.concatenate([np.zeros(ty.size, bool), np.ones(tx.size, bool)])
    order = np.argsort(ts, kind="stable")
    ts, is_x = ts[order], is_x[order]
    ix = math.floor(x) + (1 if dx > 0 else -1) * np.cumsum(is_x)
    iy = math.floor(y) + (1 if dy > 0 else -1) * np.cumsum(~is_x)
    return (np.concatenate([[t0], ts]), np.concatenate([[math.floor(x)], ix]).astype(np.int64),
            np.concatenate([[math.floor(y)], iy]).astype(np.int64),
            np.concatenate([[-1], np.where(is_x, 0, 1)]).astype(np.int64))


@nb.njit(cache=True, inline="always")
def enter_box(x, y, dx, dy, t_max, W, H):
    """Distance (cells) at which a ray from (x, y) enters the map box [0, W] x [0, H]; -1 if not within t_max.

    0 from inside the box; from outside, the slab entry plus ``ENTRY_NUDGE``.
    """
    if 0.0 <= x < W and 0.0 <= y < H:
        return 0.0
    t0 = 0.0
    t1 = t_max
    for axis in range(2):
        p = x if axis == 0 else y
        d = dx if axis == 0 else dy
        hi = W if axis == 0 else H
        if abs(d) < ZERO_DIR:
            if p < 0.0 or p >= hi:
                return -1.0
        else:
            ta = (0.0 - p) / d
            tb = (hi - p) / d
            if ta > tb:
                ta, tb = tb, ta
            t0 = max(t0, ta)
            t1 = min(t1, tb)
    if t0 > t1:
        return -1.0
    return t0 + ENTRY_NUDGE


@nb.njit(cache=True, inline="always")
def cast(x, y, dx, dy, t_max, occ):
    """Distance (cells) from (x, y) along unit (dx, dy) to the first occupied cell; t_max if none within it.

    A ray starting in an occupied cell gives 0; one starting off the map goes on from where it enters it.
    """
    H, W = occ.shape
    t0 = enter_box(x, y, dx, dy, t_max, W, H)
    if t0 < 0.0:
        return t_max
    w = walk_start(x + dx * t0, y + dy * t0, dx, dy, t0)
    if w.ix < 0 or w.ix >= W or w.iy < 0 or w.iy >= H:
        return t_max
    if occ[w.iy, w.ix]:
        return t0
    while True:
        w, t, _ = walk_step(w)
        if t > t_max:
            return t_max
        if w.ix < 0 or w.ix >= W or w.iy < 0 or w.iy >= H:
            return t_max
        if occ[w.iy, w.ix]:
            return t


@nb.njit(cache=True, inline="always")
def _ray(x, y, angle, t_max, occ):
    """One ray from (x, y) along ``angle`` (rad); non-finite input gives t_max."""
    if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(angle)):
        return t_max
    return cast(x, y, math.cos(angle), math.sin(angle), t_max, occ)


@nb.njit(cache=True)
def cast_rays_serial(cells, angles, t_max, occ):
    """Serial twin of :func:`cast_rays_parallel`."""
    out = np.empty(cells.shape[0])
    for i in range(cells.shape[0]):
        out[i] = _ray(cells[i, 0], cells[i, 1], angles[i], t_max, occ)
    return out


@nb.njit(cache=True, parallel=True)
def cast_rays_parallel(cells, angles, t_max, occ):
    """Rays from points cells (R, 2) along angles (R,) (rad): ranges (R,) in cells."""
    out = np.empty(cells.shape[0])
    for i in nb.prange(cells.shape[0]):
        out[i] = _ray(cells[i, 0], cells[i, 1], angles[i], t_max, occ)
    return out


@nb.njit(cache=True)
def cast_fans_serial(cells, theta, beams, t_max, occ):
    """Serial twin of :func:`cast_fans_parallel`."""
    out = np.empty((cells.shape[0], beams.shape[0]))
    for i in range(cells.shape[0]):
        for j in range(beams.shape[0]):
            out[i, j] = _ray(cells[i, 0], cells[i, 1], theta[i] + beams[j], t_max, occ)
    return out


@nb.njit(cache=True, parallel=True)
def cast_fans_parallel(cells, theta, beams, t_max, occ):
    """Beam fans from points cells (N, 2) with headings theta (N,) and beam angles beams (B,): (N, B) cells."""
    out = np.empty((cells.shape[0], beams.shape[0]))
    for i in nb.prange(cells.shape[0]):
        for j in range(beams.shape[0]):
            out[i, j] = _ray(cells[i, 0], cells[i, 1], theta[i] + beams[j], t_max, occ)
    return out


def cast_rays(cells, angles, t_max, occ) -> np.ndarray:
    """Ranges (R,) in cells: serial below ``PARALLEL_MIN_RAYS`` rays, else the build RAY_THREADS measured faster."""
    return RAY_THREADS.run(angles.shape[0], cast_rays_serial, cast_rays_parallel, cells, angles, t_max, occ)


def cast_fans(cells, theta, beams, t_max, occ) -> np.ndarray:
    """Ranges (N, B) in cells: serial below ``PARALLEL_MIN_RAYS`` rays (N * B), else the build FAN_THREADS
    measured faster."""
    return FAN_THREADS.run(cells.shape[0] * beams.shape[0], cast_fans_serial, cast_fans_parallel, cells, theta,
                           beams, t_max, occ)


def _enter_box_reference(x, y, dx, dy, t_max, W, H):
    """NumPy slab clipping of rays (R,) into [0, W] x [0, H]: entry distances (R,), -1 where a ray misses."""
    t0, t1 = np.zeros(x.shape), np.full(x.shape, float(t_max))
    miss = np.zeros(x.shape, bool)
    for p, d, hi in ((x, dx, W), (y, dy, H)):
        flat = np.abs(d) < ZERO_DIR
        miss |= flat & ((p < 0.0) | (p >= hi))
        with np.errstate(divide="ignore", invalid="ignore"):
            ta, tb = (0.0 - p) / d, (hi - p) / d
        lo, up = np.minimum(ta, tb), np.maximum(ta, tb)
        t0 = np.where(flat, t0, np.maximum(t0, lo))
        t1 = np.where(flat, t1, np.minimum(t1, up))
    inside = (0.0 <= x) & (x < W) & (0.0 <= y) & (y < H)
    return np.where(inside, 0.0, np.where(miss | (t0 > t1), -1.0, t0 + ENTRY_NUDGE))


def cast_rays_reference(cells, angles, t_max, occ) -> np.ndarray:
    """NumPy reference of :func:`cast_rays`: the walk's cells tested for occupancy, one ray at a time."""
    cells = np.asarray(cells, dtype=np.float64).reshape(-1, 2)
    angles = np.asarray(angles, dtype=np.float64).reshape(-1)
    H, W = occ.shape
    out = np.full(angles.shape, float(t_max))
    ok = np.isfinite(cells).all(axis=1) & np.isfinite(angles)
    dx = np.array([math.cos(a) for a in angles[ok]])  # math.cos, as the kernel (np.cos may differ by an ulp)
    dy = np.array([math.sin(a) for a in angles[ok]])
    x, y = cells[ok, 0], cells[ok, 1]
    t0 = _enter_box_reference(x, y, dx, dy, t_max, W, H)
    ranges = out[ok]
    for k in np.nonzero(t0 >= 0.0)[0]:
        ts, ix, iy, _ = walk_reference(x[k] + dx[k] * t0[k], y[k] + dy[k] * t0[k], dx[k], dy[k], t0[k], t_max)
        off = (ix < 0) | (ix >= W) | (iy < 0) | (iy >= H)
        stop = off.copy()
        stop[~off] = occ[iy[~off], ix[~off]] != 0
        if stop.any() and not off[np.argmax(stop)]:
            ranges[k] = ts[np.argmax(stop)]
    out[ok] = ranges
    return out


def cast_fans_reference(cells, theta, beams, t_max, occ) -> np.ndarray:
    """NumPy reference of :func:`cast_fans`: ranges (N, B) in cells."""
    cells = np.asarray(cells, dtype=np.float64).reshape(-1, 2)
    angles = np.asarray(theta, dtype=np.float64)[:, None] + np.asarray(beams, dtype=np.float64)[None, :]
    rays = np.repeat(cells, angles.shape[1], axis=0)
    return cast_rays_reference(rays, angles.ravel(), t_max, occ).reshape(angles.shape)
