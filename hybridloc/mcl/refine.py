"""Scan-to-map refinement of the reported estimate: the heaviest cluster's mean moved to where the scan
fits the map best nearby.

The particle filter's estimate is the weighted mean of its heaviest cluster. That mean carries the cloud's
sampling noise and its lag: the particles that survive resampling were drawn before the scan was seen, and
the tempered scan update (``likelihood.correlation_length_m``) is deliberately flat. The scan itself says
more, locally, than the cloud's mean: aligning its beam end points to the map's walls from the mean (a few
Gauss–Newton steps) gives a sharper pose. Measured on the three real logs with the shipped defaults
(``hybridloc bench reallogs``, seeds 0–2; docs/real_data.md, "Estimate refinement"), the median position error
falls by 9–42 % on every run and the relation error at full rate by 3–21 % (Intel 0.038 -> 0.030 m, FR079
0.050 -> 0.045 m); on ACES keyframed (27 relations) the relation error rises by 2–7 mm.

The objective is the likelihood field's own geometry: each used beam end point's distance d to the nearest
occupied cell (the map's exact distance field, read bilinearly between cell centres), robustified by a Cauchy
kernel of scale ``likelihood.sigma_hit_m`` (so beams on things the map lacks pull little), and end points
farther than ``likelihood.max_distance_m`` from any wall (where the field is flat) left out. No parameter of
its own beyond the switch (``cluster.refine``) and the iteration count.

The refinement only changes the *reported* pose, never the particles, and it is taken only when it stays in
the cluster (at most half a cluster bin, ``cluster.bin_xy_m / 2`` and ``cluster.bin_theta_rad / 2``, from the
mean) and does not raise the kernel's cost (Gauss–Newton is not a descent method); else the mean is reported.
So it can sharpen an estimate but never move it off the cluster the filter chose. After a (re-)initialization
nothing is aligned until the next scan update: the last scan was taken before the new particles were placed.
Nothing decides on it: the
lost detector's fit (``Estimate.fit``) and the hybrid's checks read the mean before the alignment
(``Estimate.cluster_pose``), so a filter or hybrid run takes the same decisions and draws with and without it.
With the hybrid's checks reading the aligned pose instead, the hotel's 50 x 10 kidnaps gave 287 recovered and 23
wrong switches against 292 and 18: not a gain, so they do not.

The filter's own fit, read from the likelihood field at the nearest cell, is not the guard: between poses 1–2 cm
apart it differs by its cell rounding, and as a guard it refused 36 % of the refinements on ACES.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hybridloc.geometry import wrap_angle

__all__ = ["refine_estimate", "refine_pose", "refine_pose_reference", "MAX_STEP_M"]

#: Largest translation of one Gauss–Newton step (m): a step is scaled down to it (a trust region against a
#: nearly singular system, e.g. along a featureless corridor).
MAX_STEP_M = 0.05
_DAMPING = 1e-6  # relative Levenberg–Marquardt damping of the normal matrix (keeps a corridor's system solvable)


@nb.njit(cache=True, boundscheck=False, inline="always")
def _distance(dist, px, py, ox, oy, inv):
    """Bilinear distance (m) at world point (px, py) between the four surrounding cell centres, and its
    gradient (per m): ``(on_map, d, dd/dx, dd/dy)``; off the map (or its last row / column) ``on_map`` is False."""
    h, w = dist.shape
    fx = (px - ox) * inv - 0.5  # cell centres at integer fx, fy
    fy = (py - oy) * inv - 0.5
    ix = int(math.floor(fx))
    iy = int(math.floor(fy))
    if ix < 0 or iy < 0 or ix >= w - 1 or iy >= h - 1:
        return False, 0.0, 0.0, 0.0
    ax = fx - ix
    ay = fy - iy
    d00 = dist[iy, ix]
    d10 = dist[iy, ix + 1]
    d01 = dist[iy + 1, ix]
    d11 = dist[iy + 1, ix + 1]
    d = (1 - ax) * (1 - ay) * d00 + ax * (1 - ay) * d10 + (1 - ax) * ay * d01 + ax * ay * d11
    gx = ((1 - ay) * (d10 - d00) + ay * (d11 - d01)) * inv
    gy = ((1 - ax) * (d01 - d00) + ax * (d11 - d10)) * inv
    return True, d, gx, gy


@nb.njit(cache=True, boundscheck=False)
def _system(x, y, t, ex, ey, dist, ox, oy, res, sigma, cap):
    """Normal matrix H (3, 3) and gradient b (3,) of Σ ρ(d_k) (Cauchy, scale sigma) at pose (x, y, t), and
    the number of end points used (those on the map, within ``cap`` of a wall)."""
    c, s = math.cos(t), math.sin(t)
    hm = np.zeros((3, 3))
    b = np.zeros(3)
    n = 0
    inv = 1.0 / res
    for k in range(ex.shape[0]):
        on, d, gx, gy = _distance(dist, x + c * ex[k] - s * ey[k], y + s * ex[k] + c * ey[k], ox, oy, inv)
        if not (on and d < cap):  # d < cap also drops inf (a map with no walls)
            continue
        jt = gx * (-s * ex[k] - c * ey[k]) + gy * (c * ex[k] - s * ey[k])
        r = d / sigma
        wk = 1.0 / (1.0 + r * r)
        j0, j1, j2 = gx, gy, jt
        hm[0, 0] += wk * j0 * j0
        hm[0, 1] += wk * j0 * j1
        hm[0, 2] += wk * j0 * j2
        hm[1, 1] += wk * j1 * j1
        hm[1, 2] += wk * j1 * j2
        hm[2, 2] += wk * j2 * j2
        b[0] += wk * j0 * d
        b[1] += wk * j1 * d
        b[2] += wk * j2 * d
        n += 1
    hm[1, 0] = hm[0, 1]
    hm[2, 0] = hm[0, 2]
    hm[2, 1] = hm[1, 2]
    return hm, b, n


@nb.njit(cache=True, boundscheck=False)
def _cost(x, y, t, ex, ey, dist, ox, oy, res, sigma, cap):
    """Σ_k log(1 + (min(d_k, cap) / sigma)²) over every end point (off the map: d = cap), the objective."""
    c, s = math.cos(t), math.sin(t)
    inv = 1.0 / res
    top = math.log(1.0 + (cap / sigma) ** 2)
    total = 0.0
    for k in range(ex.shape[0]):
        on, d, _, _ = _distance(dist, x + c * ex[k] - s * ey[k], y + s * ex[k] + c * ey[k], ox, oy, inv)
        total += math.log(1.0 + (d / sigma) ** 2) if on and d < cap else top
    return total


@nb.njit(cache=True)
def _refine(pose, ex, ey, dist, ox, oy, res, sigma, cap, iterations, min_points, max_step):
    x, y, t = pose[0], pose[1], pose[2]
    start = _cost(x, y, t, ex, ey, dist, ox, oy, res, sigma, cap)
    for _ in range(iterations):
        hm, b, n = _system(x, y, t, ex, ey, dist, ox, oy, res, sigma, cap)
        if n < min_points:
            break
        for i in range(3):
            hm[i, i] += _DAMPING * (hm[i, i] + 1e-12)
        dx = -np.linalg.solve(hm, b)
        step = max(abs(dx[0]), abs(dx[1]))
        if step > max_step:
            dx *= max_step / step
        x += dx[0]
        y += dx[1]
        t += dx[2]
        if max(abs(dx[0]), abs(dx[1])) < 1e-5 and abs(dx[2]) < 1e-5:
            break
    if _cost(x, y, t, ex, ey, dist, ox, oy, res, sigma, cap) > start:
        return pose.copy()  # Gauss-Newton is not a descent method: never report a worse alignment
    return np.array([x, y, t])


def refine_pose(pose, endpoints_m, dist, origin, resolution: float, sigma_m: float, max_distance_m: float,
                iterations: int = 10, min_points: int = 10) -> np.ndarray:
    """Gauss–Newton alignment of scan end points to the map's walls from ``pose`` (see the module docstring).

    Args:
        pose: (3,) start pose (m, m, rad), the robot in the map frame.
        endpoints_m: (K, 2) beam end points in the robot frame (m).
        dist: (H, W) distance (m) from each cell centre to the nearest occupied cell
            (:meth:`hybridloc.grid.OccupancyGrid.distance_field`), ``dist[iy, ix]``.
        origin: (x, y) of the map's lower-left corner (m); resolution: cell size (m).
        sigma_m: Cauchy scale of a beam's distance (m); max_distance_m: end points farther from a wall are left out.
        iterations: Gauss–Newton steps at most; min_points: fewer usable end points stop it.

    Returns:
        (3,) the refined pose, heading wrapped to (-π, π] (the start pose when nothing could be used).
    """
    p = np.asarray(pose, dtype=np.float64).reshape(3)
    e = np.asarray(endpoints_m, dtype=np.float64).reshape(-1, 2)
    out = _refine(p, np.ascontiguousarray(e[:, 0]), np.ascontiguousarray(e[:, 1]), dist, float(origin[0]),
                  float(origin[1]), float(resolution), float(sigma_m), float(max_distance_m), int(iterations),
                  int(min_points), MAX_STEP_M)
    if not np.array_equal(out, p):
        out[2] = wrap_angle(out[2])
    return out


def refine_pose_reference(pose, endpoints_m, grid, sigma_m: float, max_distance_m: float, iterations: int = 10,
                          min_points: int = 10) -> np.ndarray:
    """The same refinement in plain NumPy (the test reference of :func:`refine_pose`), on an
    :class:`~hybridloc.grid.OccupancyGrid`."""
    dist = grid.distance_field()
    h, w = dist.shape
    e = np.asarray(endpoints_m, dtype=np.float64).reshape(-1, 2)
    x0 = np.asarray(pose, dtype=np.float64).reshape(3)
    res, ox, oy = grid.resolution, grid.origin[0], grid.origin[1]

    def distances(x):  # bilinear distance and its gradient at each end point on the map; which are on it
        c, s = math.cos(x[2]), math.sin(x[2])
        fx = (x[0] + c * e[:, 0] - s * e[:, 1] - ox) / res - 0.5
        fy = (x[1] + s * e[:, 0] + c * e[:, 1] - oy) / res - 0.5
        ix, iy = np.floor(fx).astype(np.int64), np.floor(fy).astype(np.int64)
        on = (ix >= 0) & (iy >= 0) & (ix < w - 1) & (iy < h - 1)
        ix, iy, ax, ay = ix[on], iy[on], (fx - np.floor(fx))[on], (fy - np.floor(fy))[on]
        d00, d10, d01, d11 = dist[iy, ix], dist[iy, ix + 1], dist[iy + 1, ix], dist[iy + 1, ix + 1]
        d = (1 - ax) * (1 - ay) * d00 + ax * (1 - ay) * d10 + (1 - ax) * ay * d01 + ax * ay * d11
        gx = ((1 - ay) * (d10 - d00) + ay * (d11 - d01)) / res
        return d, gx, ((1 - ax) * (d01 - d00) + ax * (d11 - d10)) / res, on

    def cost(x):
        d = np.minimum(distances(x)[0], max_distance_m)
        top = math.log1p((max_distance_m / sigma_m) ** 2)
        return float(np.log1p((d / sigma_m) ** 2).sum() + (e.shape[0] - d.size) * top)

    x = x0.copy()
    for _ in range(iterations):
        c, s = math.cos(x[2]), math.sin(x[2])
        d, gx, gy, on = distances(x)
        use = d < max_distance_m
        if use.sum() < min_points:
            break
        ex, ey = e[on, 0][use], e[on, 1][use]
        jac = np.column_stack([gx[use], gy[use], gx[use] * (-s * ex - c * ey) + gy[use] * (c * ex - s * ey)])
        wk = 1.0 / (1.0 + (d[use] / sigma_m) ** 2)
        hm = jac.T @ (jac * wk[:, None])
        hm[np.diag_indices(3)] += _DAMPING * (np.diag(hm) + 1e-12)
        dx = -np.linalg.solve(hm, jac.T @ (wk * d[use]))
        step = max(abs(dx[0]), abs(dx[1]))
        if step > MAX_STEP_M:
            dx *= MAX_STEP_M / step
        x += dx
        if max(abs(dx[0]), abs(dx[1])) < 1e-5 and abs(dx[2]) < 1e-5:
            break
    if cost(x) > cost(x0):
        return x0.copy()
    if not np.array_equal(x, x0):
        x[2] = wrap_angle(x[2])
    return x


def refine_estimate(pose, last_endpoints, grid, params) -> np.ndarray:
    """The pose the localizer reports for its heaviest cluster's mean ``pose`` (3,): :func:`refine_pose` on the
    last scan's used end points, kept only within half a cluster bin of the mean and where the scan fits it at
    least as well (see the module docstring); else ``pose`` itself.

    Args:
        last_endpoints: ``(LikelihoodField, endpoints (K, 2))`` of the last scan update, or None (no scan yet).
        grid: the map (:class:`~hybridloc.grid.OccupancyGrid`); params: the :class:`~hybridloc.mcl.params.MCLParams`.
    """
    cp = params.cluster
    if not cp.refine or last_endpoints is None or last_endpoints[1].shape[0] == 0:
        return pose
    lf, e = last_endpoints
    lp = lf.params
    r = refine_pose(pose, e, grid.distance_field(), grid.origin, grid.resolution, lp.sigma_hit_m,
                    lp.max_distance_m, cp.refine_iterations)
    d = r - pose
    if (math.hypot(d[0], d[1]) > 0.5 * cp.bin_xy_m or abs(wrap_angle(d[2])) > 0.5 * cp.bin_theta_rad
            or not np.isfinite(r).all()):
        return pose
    return r
