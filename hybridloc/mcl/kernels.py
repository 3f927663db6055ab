"""Hot kernels of the likelihood-field scan model: a numba parallel version and a NumPy reference.

Both evaluate, for every particle pose ``(x, y, theta)`` (N, 3) and every used beam endpoint
(B, 2) given in the robot (base) frame **in cell units**, the sum over beams of a precomputed
per-cell log-likelihood ``llf[iy, ix]`` (float32, (H, W), row 0 at the smallest y):

    gx = (x - ox) / res,  gy = (y - oy) / res                      (particle in cells)
    ex = gx + cos(theta) * bx_j - sin(theta) * by_j                 (endpoint in cells)
    ey = gy + sin(theta) * bx_j + cos(theta) * by_j
    out_i = sum_j  llf[floor(ey), floor(ex)]  if the endpoint is on the map else  off_map

One sin/cos per particle; the sensor mounting pose is folded into (bx, by) once per scan by
:class:`hybridloc.mcl.likelihood.LikelihoodField`. The arithmetic is float64 on both sides and in
the same order, so the two agree to round-off of the float32 sum (tested in
tests/mcl/test_kernels.py). The shape of the numba loop (prange over particles, an inner loop of
gathers with one float compare for the bounds, no floor for in-map points since they are >= 0) is
what ``hybridloc bench mcl`` measures against ``hybridloc/bench/lf_ref.cpp``.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

__all__ = ["likelihood_field_numba", "likelihood_field_numba_serial", "likelihood_field_numpy", "log_likelihood_grid"]


def log_likelihood_grid(distance_m: np.ndarray, z_hit: float, z_rand: float, sigma_hit_m: float,
                        random_span_m: float, max_distance_m: float = np.inf) -> np.ndarray:
    """Per-cell beam log-likelihood (H, W) float32 from a distance field (H, W) in metres.

    log(z_hit * N(min(d, d_max); 0, sigma_hit) + z_rand / span), the likelihood-field model of
    Probabilistic Robotics table 6.3 (z_hit, z_rand, sigma_hit; the book's span is the sensor's
    range_max) kept in the log domain. An infinite distance (no obstacle on the map) gives the floor
    log(z_rand / span).
    """
    d = np.minimum(np.asarray(distance_m, dtype=np.float64), max_distance_m)
    gauss = np.exp(-0.5 * (d / sigma_hit_m) ** 2) / (math.sqrt(2.0 * math.pi) * sigma_hit_m)
    gauss = np.where(np.isfinite(d), gauss, 0.0)
    return np.log(z_hit * gauss + z_rand / random_span_m).astype(np.float32)


@nb.njit(cache=True, fastmath=True, boundscheck=False, inline="always")
def _particle_sum(poses, i, bx, by, llf, origin_x, origin_y, inv_res, off_map):
    """Σ_j llf at the beam endpoints of particle i: one sin/cos, then a rotate + gather + add per beam."""
    H, W = llf.shape
    fw = float(W)
    fh = float(H)
    c = math.cos(poses[i, 2])
    s = math.sin(poses[i, 2])
    gx = (poses[i, 0] - origin_x) * inv_res
    gy = (poses[i, 1] - origin_y) * inv_res
    acc = np.float32(0.0)
    for j in range(bx.shape[0]):
        ex = gx + (c * bx[j] - s * by[j])
        ey = gy + (s * bx[j] + c * by[j])
        if ex >= 0.0 and ex < fw and ey >= 0.0 and ey < fh:
            acc += llf[int(ey), int(ex)]  # int() truncates == floor for values >= 0
        else:
            acc += off_map
    return acc


@nb.njit(cache=True, parallel=True, fastmath=True, boundscheck=False)
def likelihood_field_numba(poses, bx, by, llf, origin_x, origin_y, inv_res, off_map):
    """Sum of per-beam log-likelihoods (N,) float64.

    Args:
        poses: (N, 3) float64 particle poses (m, m, rad); must be finite.
        bx, by: (B,) float64 beam endpoints in the robot frame, in cells (metres / resolution).
        llf: (H, W) float32 log-likelihood grid, llf[iy, ix].
        origin_x, origin_y: map origin (m); inv_res: 1 / resolution (cells per m).
        off_map: log-likelihood of an endpoint outside the map.
    """
    out = np.empty(poses.shape[0])
    for i in nb.prange(poses.shape[0]):
        out[i] = _particle_sum(poses, i, bx, by, llf, origin_x, origin_y, inv_res, off_map)
    return out


@nb.njit(cache=True, fastmath=True, boundscheck=False)
def likelihood_field_numba_serial(poses, bx, by, llf, origin_x, origin_y, inv_res, off_map):
    """Single-threaded twin of :func:`likelihood_field_numba` (same loop, same result).

    Used for small batches (N × B below ``LikelihoodFieldParams.parallel_min_evals``): on this
    shared 2-core machine an OpenMP region costs about 15 ms whenever the cores are busy with other
    processes, while 2k particles × 60 beams take 0.3 ms on one thread (hybridloc bench mcl).
    """
    out = np.empty(poses.shape[0])
    for i in range(poses.shape[0]):
        out[i] = _particle_sum(poses, i, bx, by, llf, origin_x, origin_y, inv_res, off_map)
    return out


def likelihood_field_numpy(poses, bx, by, llf, origin_x, origin_y, inv_res, off_map):
    """Plain NumPy reference of :func:`likelihood_field_numba` (same arguments, same result)."""
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    bx = np.asarray(bx, dtype=np.float64)
    by = np.asarray(by, dtype=np.float64)
    H, W = llf.shape
    c = np.cos(poses[:, 2])[:, None]
    s = np.sin(poses[:, 2])[:, None]
    gx = ((poses[:, 0] - origin_x) * inv_res)[:, None]
    gy = ((poses[:, 1] - origin_y) * inv_res)[:, None]
    ex = gx + (c * bx[None, :] - s * by[None, :])
    ey = gy + (s * bx[None, :] + c * by[None, :])
    inside = (ex >= 0.0) & (ex < W) & (ey >= 0.0) & (ey < H)
    ix = np.where(inside, ex, 0.0).astype(np.int64)
    iy = np.where(inside, ey, 0.0).astype(np.int64)
    vals = np.where(inside, llf[iy, ix], np.float32(off_map)).astype(np.float32)
    return vals.sum(axis=1, dtype=np.float64)
