"""Scan odometry: the robot's motion between two filter steps measured by matching their scans, used as a
second motion source beside the wheels.

Wheel odometry fails in ways no Gaussian describes: FR079's reports 0.5 m forward per keyframe while the
robot backs up 0.5 m, five keyframes in a row (docs/real_data.md); another log's heading is off by 2.6° a
step. A blind heavy tail on the wheel model (a share of the particles moved with a wider spread) covers one
such step, not five, and when scans are far apart its wide heading draws let the cloud jump into a
look-alike orientation the map happens to fit better (FR079 keyframed, scan 3232: a pose turned 87° fits
the scan at −0.09 per beam, the true one at −0.53). Here the scans themselves say how the robot moved.

The motion model becomes a mixture of the two sources: each step, :attr:`ScanOdometryParams.fraction` of
the particles per scan-odometry candidate are moved by that candidate's increment instead of the wheels'
(with the same noise model, in the same kernel: :func:`hybridloc.mcl.motion.move_particles` with
``alternatives``; each particle's own stream picks its source), the rest by the wheels. The
scan update then weighs them all alike: the target's motion model is that mixture, so no correction is
needed. Where both sources agree, nothing changes; where they disagree, the particles of the one the map
confirms survive resampling.

The matcher is a correlative scan matcher (Olson, "Real-time correlative scan matching", ICRA 2009): the
previous step's points (robot frame, within ``max_range_m``) are drawn into a score raster (a Gaussian of
``sigma_m`` around each point, the maximum where they overlap); the current points, rotated and shifted by
each candidate increment of a coarse grid, are scored by the mean raster value under them. The ``candidates``
best distinct peaks of the coarse grid are refined on a grid four times finer (the coarse cell around each).
The search window grows with the wheel step (a wheel step may be wrong by its own size, in any
direction): ±min(``window_m``, ``pad_m`` + 1.5 |t|) in translation around zero motion, ±min(``window_rad``,
``pad_rad`` + |θ| / 2) in heading around the wheel heading change. At the default settings one step
takes about 0.5 ms (numba; 0.57 ms on the demo's 1,150-beam scans, a scratch timing loop).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hybridloc.geometry import relative
from hybridloc.mcl.params import ScanOdometryParams

__all__ = ["ScanOdometry", "scan_points", "score_raster", "match_candidates",
           "match_candidates_reference"]


def scan_points(scan, mount_pose, max_range_m: float) -> np.ndarray:
    """The valid beams' end points (K, 2) in the robot frame (m), those within ``max_range_m``."""
    r = np.asarray(scan.ranges, dtype=np.float64)
    ok = np.asarray(scan.valid) & (r <= max_range_m)
    a = scan.angle_min + scan.angle_increment * np.nonzero(ok)[0].astype(np.float64)
    mx, my, mt = (float(v) for v in mount_pose)
    return np.column_stack([mx + r[ok] * np.cos(a + mt), my + r[ok] * np.sin(a + mt)])


@nb.njit(cache=True, boundscheck=False)
def _stamp(points, lo_x, lo_y, res, h, w, sigma):
    """(H, W) float32 raster: max over points of exp(-d² / 2σ²) within 3σ of each point (cell centres); the
    Gaussian is separable, so 2 (2r + 1) exps a point, not (2r + 1)²."""
    out = np.zeros((h, w), dtype=np.float32)
    r = int(math.ceil(3.0 * sigma / res))
    inv = 1.0 / (2.0 * sigma * sigma)
    ex = np.empty(2 * r + 1)
    ey = np.empty(2 * r + 1)
    for k in range(points.shape[0]):
        cx = int((points[k, 0] - lo_x) / res)
        cy = int((points[k, 1] - lo_y) / res)
        for j in range(2 * r + 1):
            dx = lo_x + (cx - r + j + 0.5) * res - points[k, 0]
            dy = lo_y + (cy - r + j + 0.5) * res - points[k, 1]
            ex[j] = math.exp(-dx * dx * inv)
            ey[j] = math.exp(-dy * dy * inv)
        for iy in range(max(0, cy - r), min(h, cy + r + 1)):
            for ix in range(max(0, cx - r), min(w, cx + r + 1)):
                v = ex[ix - cx + r] * ey[iy - cy + r]
                if v > out[iy, ix]:
                    out[iy, ix] = v
    return out


def score_raster(points: np.ndarray, res: float, sigma: float, margin: float):
    """(raster (H, W) float32, lo_x, lo_y) of points (K, 2): their bounding box plus ``margin`` (m)."""
    lo = points.min(axis=0) - margin
    hi = points.max(axis=0) + margin
    w, h = (int(math.ceil(v)) + 1 for v in (hi - lo) / res)
    return _stamp(np.ascontiguousarray(points, dtype=np.float64), float(lo[0]), float(lo[1]), res, h, w,
                  sigma), float(lo[0]), float(lo[1])


@nb.njit(cache=True, boundscheck=False, inline="always")
def _rotation_scores(q, raster, lo_x, lo_y, res, cx, cy, t, nx, step_xy, out, it, rq):
    h, w = raster.shape
    m = q.shape[0]
    inv = 1.0 / res
    c, s = math.cos(t), math.sin(t)
    for k in range(m):
        rq[k, 0] = (c * q[k, 0] - s * q[k, 1] - lo_x) * inv
        rq[k, 1] = (s * q[k, 0] + c * q[k, 1] - lo_y) * inv
    for ix in range(2 * nx + 1):
        ox = (cx + (ix - nx) * step_xy) * inv
        for iy in range(2 * nx + 1):
            oy = (cy + (iy - nx) * step_xy) * inv
            tot = 0.0
            for k in range(m):
                gx = rq[k, 0] + ox
                gy = rq[k, 1] + oy
                if 0.0 <= gx < w and 0.0 <= gy < h:
                    tot += raster[int(gy), int(gx)]
            out[it, ix, iy] = tot / m


@nb.njit(cache=True, boundscheck=False, parallel=True)
def _grid_scores_parallel(q, raster, lo_x, lo_y, res, cx, cy, ct, nx, step_xy, nt, step_t):
    out = np.zeros((2 * nt + 1, 2 * nx + 1, 2 * nx + 1))
    for it in nb.prange(2 * nt + 1):
        rq = np.empty((q.shape[0], 2))
        _rotation_scores(q, raster, lo_x, lo_y, res, cx, cy, ct + (it - nt) * step_t, nx, step_xy, out, it, rq)
    return out


@nb.njit(cache=True, boundscheck=False)
def _grid_scores_serial(q, raster, lo_x, lo_y, res, cx, cy, ct, nx, step_xy, nt, step_t):
    out = np.zeros((2 * nt + 1, 2 * nx + 1, 2 * nx + 1))
    rq = np.empty((q.shape[0], 2))
    for it in range(2 * nt + 1):
        _rotation_scores(q, raster, lo_x, lo_y, res, cx, cy, ct + (it - nt) * step_t, nx, step_xy, out, it, rq)
    return out


#: point lookups from which the grid's headings run on two threads (below, a parallel region costs more)
PARALLEL_MIN_LOOKUPS = 400_000


def _grid_scores(q, raster, lo_x, lo_y, res, cx, cy, ct, nx, step_xy, nt, step_t):
    """Mean raster value under q (M, 2) moved by every (x, y, θ) of the grid (2 nt + 1, 2 nx + 1, 2 nx + 1)
    centred on (cx, cy, ct): scores[it, ix, iy] (nearest cell; 0 off the raster). From
    :data:`PARALLEL_MIN_LOOKUPS` on, the headings run in parallel, each by the same code (the same numbers)."""
    big = (2 * nt + 1) * (2 * nx + 1) ** 2 * q.shape[0] >= PARALLEL_MIN_LOOKUPS
    return (_grid_scores_parallel if big else _grid_scores_serial)(q, raster, lo_x, lo_y, res, cx, cy, ct, nx,
                                                                     step_xy, nt, step_t)


def _peaks(scores, k: int, sup_xy: int, sup_t: int) -> list[tuple[int, int, int]]:
    """Indices of up to k maxima of scores (T, X, Y), each suppressing ±sup cells around it."""
    s = scores.copy()
    out = []
    for _ in range(k):
        i = np.unravel_index(int(np.argmax(s)), s.shape)
        if not s[i] > 0:
            break
        out.append(tuple(int(v) for v in i))
        t, x, y = i
        s[max(0, t - sup_t):t + sup_t + 1, max(0, x - sup_xy):x + sup_xy + 1, max(0, y - sup_xy):y + sup_xy + 1] = -1
    return out


def _evenly(points: np.ndarray, k: int) -> np.ndarray:
    """At most k of the points (M, 2), evenly spread over the scan's beam order (contiguous)."""
    return np.ascontiguousarray(points[np.linspace(0, points.shape[0] - 1, min(k, points.shape[0])).astype(np.int64)])


def _windows(u: np.ndarray, p: ScanOdometryParams) -> tuple[float, float]:
    return (min(p.window_m, p.pad_m + 1.5 * math.hypot(u[0], u[1])),
            min(p.window_rad, p.pad_rad + 0.5 * abs(u[2])))


def match_candidates(prev: np.ndarray, cur: np.ndarray, u: np.ndarray, p: ScanOdometryParams,
                     grid_scores=_grid_scores) -> np.ndarray:
    """Up to ``p.candidates`` increments that match the current points ``cur`` (M, 2) to the previous ``prev``
    (P, 2) (robot frames, m), best first, searched around the wheel increment ``u`` (3,): rows (K, 4) x, y, θ
    (m, m, rad: the current robot pose in the previous one's frame) and the score (mean raster value, 0..1)."""
    half_xy, half_t = _windows(u, p)
    step_xy, step_t = 2.0 * p.resolution_m, 0.025
    nx, nt = max(1, int(math.ceil(half_xy / step_xy))), max(1, int(math.ceil(half_t / step_t)))
    raster, lo_x, lo_y = score_raster(_evenly(prev, 3 * p.points), p.resolution_m, p.sigma_m, 3.0 * p.sigma_m)
    q = _evenly(cur, p.points)
    coarse = grid_scores(q, raster, lo_x, lo_y, p.resolution_m, 0.0, 0.0, float(u[2]), nx, step_xy, nt, step_t)
    rows = []
    for it, ix, iy in _peaks(coarse, p.candidates, sup_xy=2, sup_t=2):  # peaks at least 0.2 m or 0.05 rad apart
        cx, cy, ct = (ix - nx) * step_xy, (iy - nx) * step_xy, float(u[2]) + (it - nt) * step_t
        # the coarse cell around the peak on a grid four times finer: ±2 fine steps is ±half a coarse step
        fine = grid_scores(q, raster, lo_x, lo_y, p.resolution_m, cx, cy, ct, 2, step_xy / 4, 2, step_t / 4)
        jt, jx, jy = np.unravel_index(int(np.argmax(fine)), fine.shape)
        rows.append((cx + (jx - 2) * step_xy / 4, cy + (jy - 2) * step_xy / 4, ct + (jt - 2) * step_t / 4,
                     float(fine[jt, jx, jy])))
    return np.array(rows, dtype=np.float64).reshape(-1, 4)


def _grid_scores_reference(q, raster, lo_x, lo_y, res, cx, cy, ct, nx, step_xy, nt, step_t):
    """NumPy twin of :func:`_grid_scores` (for tests)."""
    h, w = raster.shape
    out = np.zeros((2 * nt + 1, 2 * nx + 1, 2 * nx + 1))
    for it in range(2 * nt + 1):
        t = ct + (it - nt) * step_t
        c, s = math.cos(t), math.sin(t)
        rx = (c * q[:, 0] - s * q[:, 1] - lo_x) / res
        ry = (s * q[:, 0] + c * q[:, 1] - lo_y) / res
        for ix in range(2 * nx + 1):
            gx = rx + (cx + (ix - nx) * step_xy) / res
            for iy in range(2 * nx + 1):
                gy = ry + (cy + (iy - nx) * step_xy) / res
                ok = (gx >= 0) & (gx < w) & (gy >= 0) & (gy < h)
                vals = raster[gy[ok].astype(np.int64), gx[ok].astype(np.int64)]
                out[it, ix, iy] = vals.sum(dtype=np.float64) / q.shape[0]
    return out


def match_candidates_reference(prev, cur, u, p: ScanOdometryParams) -> np.ndarray:
    """:func:`match_candidates` on the NumPy grid scorer (for tests)."""
    return match_candidates(prev, cur, u, p, grid_scores=_grid_scores_reference)


class ScanOdometry:
    """The previous filter step's scan points and the candidates of the current step (none while disabled, on
    the first step, after a step without a scan, or with fewer than ``min_points`` valid points in either).

    Args:
        params: :class:`ScanOdometryParams`.
        mount_pose: the laser's pose on the robot (x, y, yaw) (m, m, rad).
    """

    def __init__(self, params: ScanOdometryParams, mount_pose=(0.0, 0.0, 0.0)):
        self.params = params
        self.mount = tuple(float(v) for v in mount_pose)
        self.prev: np.ndarray | None = None

    def step(self, scan, odom_prev, odom_now) -> np.ndarray:
        """The candidates (K, 4) of this step (none without a previous scan or enough points), and this scan
        kept for the next step. ``odom_prev`` / ``odom_now``: the wheel odometry poses of the two steps."""
        p = self.params
        on = p.enabled and p.fraction > 0
        cur = scan_points(scan, self.mount, p.max_range_m) if on and scan is not None else None
        prev, self.prev = self.prev, cur
        if prev is None or cur is None or prev.shape[0] < p.min_points or cur.shape[0] < p.min_points:
            return np.zeros((0, 4))
        return match_candidates(prev, cur, relative(odom_prev, odom_now), p)

