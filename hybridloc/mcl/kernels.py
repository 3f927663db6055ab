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

Compact storage (``LikelihoodFieldParams.storage``: ``uint16`` / ``uint8``): the per-cell log-likelihood
is kept as integer codes q = round((llf - lo) / step) with lo = the off-map floor and step = (peak - lo) /
(2^bits - 1), so an off-map endpoint is code 0. The code kernels sum the integer codes exactly and return
``K * lo + step * Σ q``: each beam is within step / 2 of the exact value (3.8e-5 nats for uint16, 0.0099 for
uint8 at the defaults), and the serial, parallel and NumPy kernels agree to round-off of one multiply-add.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

__all__ = ["likelihood_field_numba", "likelihood_field_numba_serial", "likelihood_field_numpy", "log_likelihood_grid",
           "log_likelihood_codes", "likelihood_codes_numba", "likelihood_codes_numba_serial", "likelihood_codes_numpy"]

ROWS_PER_BLOCK = 256  # the per-cell fields are built in blocks of rows: no (H, W) float64 temporaries


def log_likelihood_grid(distance_m: np.ndarray, z_hit: float, z_rand: float, sigma_hit_m: float,
                        random_span_m: float, max_distance_m: float = np.inf) -> np.ndarray:
    """Per-cell beam log-likelihood (H, W) float32 from a distance field (H, W) in metres.

    log(z_hit * N(min(d, d_max); 0, sigma_hit) + z_rand / span), the likelihood-field model of
    Probabilistic Robotics table 6.3 (z_hit, z_rand, sigma_hit; the book's span is the sensor's
    range_max) kept in the log domain. An infinite distance (no obstacle on the map) gives the floor
    log(z_rand / span).
    """
    distance_m = np.asarray(distance_m)
    out = np.empty(distance_m.shape, dtype=np.float32)
    for r in range(0, distance_m.shape[0], ROWS_PER_BLOCK):
        out[r:r + ROWS_PER_BLOCK] = _log_lik64(distance_m[r:r + ROWS_PER_BLOCK], z_hit, z_rand, sigma_hit_m,
                                               random_span_m, max_distance_m)
    return out


def _log_lik64(distance_m, z_hit, z_rand, sigma_hit_m, random_span_m, max_distance_m) -> np.ndarray:
    d = np.minimum(np.asarray(distance_m, dtype=np.float64), max_distance_m)
    gauss = np.exp(-0.5 * (d / sigma_hit_m) ** 2) / (math.sqrt(2.0 * math.pi) * sigma_hit_m)
    gauss = np.where(np.isfinite(d), gauss, 0.0)
    return np.log(z_hit * gauss + z_rand / random_span_m)


def log_likelihood_codes(distance_m: np.ndarray, z_hit: float, z_rand: float, sigma_hit_m: float,
                         random_span_m: float, max_distance_m: float, lo: float, step: float,
                         dtype=np.uint16) -> np.ndarray:
    """The per-cell log-likelihood of :func:`log_likelihood_grid` as integer codes (H, W) of ``dtype``
    (uint8 / uint16): round((llf - lo) / step) clipped to the type's range, computed from the float64 value
    (not the float32 grid). ``lo`` is the value of code 0 (the floor), ``step`` the value of one code."""
    distance_m = np.asarray(distance_m)
    out = np.empty(distance_m.shape, dtype=dtype)
    top = float(np.iinfo(dtype).max)
    for r in range(0, distance_m.shape[0], ROWS_PER_BLOCK):
        v = _log_lik64(distance_m[r:r + ROWS_PER_BLOCK], z_hit, z_rand, sigma_hit_m, random_span_m, max_distance_m)
        out[r:r + ROWS_PER_BLOCK] = np.clip(np.rint((v - lo) / step), 0.0, top)
    return out


@nb.njit(cache=True, fastmath=True, boundscheck=False, inline="always")
def _pose_in_cells(poses, i, shape, origin_x, origin_y, inv_res):
    """The per-particle set-up of both likelihood kernels: grid width and height (float), cos θ, sin θ and
    the pose in cells (gx, gy)."""
    H, W = shape
    return (float(W), float(H), math.cos(poses[i, 2]), math.sin(poses[i, 2]), (poses[i, 0] - origin_x) * inv_res,
            (poses[i, 1] - origin_y) * inv_res)


@nb.njit(cache=True, fastmath=True, boundscheck=False, inline="always")
def _particle_sum(poses, i, bx, by, llf, origin_x, origin_y, inv_res, off_map):
    """Σ_j llf at the beam endpoints of particle i: one sin/cos, then a rotate + gather + add per beam."""
    fw, fh, c, s, gx, gy = _pose_in_cells(poses, i, llf.shape, origin_x, origin_y, inv_res)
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

    Chosen per size by timing both (:mod:`hybridloc.threadchoice`, ``LikelihoodFieldParams.parallel_min_evals:
    null``) or below a fixed ``parallel_min_evals``: on this shared 2-core machine an OpenMP region costs
    about 15 ms whenever the cores are busy with other processes, while 2k particles × 60 beams take 0.3 ms
    on one thread (hybridloc bench mcl). The per-particle loop is the parallel kernel's, so the two return
    the same numbers bit for bit (tests/test_threadchoice.py).
    """
    out = np.empty(poses.shape[0])
    for i in range(poses.shape[0]):
        out[i] = _particle_sum(poses, i, bx, by, llf, origin_x, origin_y, inv_res, off_map)
    return out


def _endpoint_cells_numpy(poses, bx, by, shape, origin_x, origin_y, inv_res):
    """The NumPy references' common part: beam endpoints of every pose in cells, (N, B) each.

    Returns (inside, ix, iy): bool mask of endpoints on the (H, W) grid ``shape``, and their integer
    cell indices (0 where outside).
    """
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    bx = np.asarray(bx, dtype=np.float64)
    by = np.asarray(by, dtype=np.float64)
    H, W = shape
    c = np.cos(poses[:, 2])[:, None]
    s = np.sin(poses[:, 2])[:, None]
    gx = ((poses[:, 0] - origin_x) * inv_res)[:, None]
    gy = ((poses[:, 1] - origin_y) * inv_res)[:, None]
    ex = gx + (c * bx[None, :] - s * by[None, :])
    ey = gy + (s * bx[None, :] + c * by[None, :])
    inside = (ex >= 0.0) & (ex < W) & (ey >= 0.0) & (ey < H)
    ix = np.where(inside, ex, 0.0).astype(np.int64)
    iy = np.where(inside, ey, 0.0).astype(np.int64)
    return inside, ix, iy


def likelihood_field_numpy(poses, bx, by, llf, origin_x, origin_y, inv_res, off_map):
    """Plain NumPy reference of :func:`likelihood_field_numba` (same arguments, same result)."""
    inside, ix, iy = _endpoint_cells_numpy(poses, bx, by, llf.shape, origin_x, origin_y, inv_res)
    vals = np.where(inside, llf[iy, ix], np.float32(off_map)).astype(np.float32)
    return vals.sum(axis=1, dtype=np.float64)


@nb.njit(cache=True, fastmath=True, boundscheck=False, inline="always")
def _particle_codes(poses, i, bx, by, codes, origin_x, origin_y, inv_res):
    """Σ_j codes at the beam endpoints of particle i (int64, exact); off-map endpoints add code 0."""
    fw, fh, c, s, gx, gy = _pose_in_cells(poses, i, codes.shape, origin_x, origin_y, inv_res)
    acc = 0
    for j in range(bx.shape[0]):
        ex = gx + (c * bx[j] - s * by[j])
        ey = gy + (s * bx[j] + c * by[j])
        if ex >= 0.0 and ex < fw and ey >= 0.0 and ey < fh:
            acc += codes[int(ey), int(ex)]
    return acc


@nb.njit(cache=True, parallel=True, fastmath=True, boundscheck=False)
def likelihood_codes_numba(poses, bx, by, codes, origin_x, origin_y, inv_res, lo, step):
    """Sum of per-beam log-likelihoods (N,) float64 from a coded field: K·lo + step·Σ_j code_j.

    Args as :func:`likelihood_field_numba`, with ``codes`` (H, W) uint8 / uint16 instead of the float32
    grid and ``lo`` (the value of code 0, also the off-map value) and ``step`` (the value of one code).
    """
    out = np.empty(poses.shape[0])
    k = float(bx.shape[0])
    for i in nb.prange(poses.shape[0]):
        out[i] = k * lo + step * float(_particle_codes(poses, i, bx, by, codes, origin_x, origin_y, inv_res))
    return out


@nb.njit(cache=True, fastmath=True, boundscheck=False)
def likelihood_codes_numba_serial(poses, bx, by, codes, origin_x, origin_y, inv_res, lo, step):
    """Single-threaded twin of :func:`likelihood_codes_numba` (same loop, same result)."""
    out = np.empty(poses.shape[0])
    k = float(bx.shape[0])
    for i in range(poses.shape[0]):
        out[i] = k * lo + step * float(_particle_codes(poses, i, bx, by, codes, origin_x, origin_y, inv_res))
    return out


def likelihood_codes_numpy(poses, bx, by, codes, origin_x, origin_y, inv_res, lo, step):
    """Plain NumPy reference of :func:`likelihood_codes_numba` (same arguments, same result)."""
    inside, ix, iy = _endpoint_cells_numpy(poses, bx, by, codes.shape, origin_x, origin_y, inv_res)
    q = np.where(inside, codes[iy, ix], 0).astype(np.int64).sum(axis=1)
    return float(bx.shape[0]) * lo + step * q.astype(np.float64)
