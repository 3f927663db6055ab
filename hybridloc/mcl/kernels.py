"""Hot kernels of the likelihood-field scan model: a numba parallel version and a NumPy reference.

Both evaluate, for every particle pose ``(x, y, theta)`` (N, 3) and every used beam endpoint
(B, 2) given in the robot (base) frame **in cell units**, the sum over beams of a precomputed
per-cell log-likelihood ``llf[iy, ix]`` (float32, (H, W), row 0 at the smallest y):

    gx = (x - ox) / res,  gy = (y - oy) / res                      (particle in cells)
    ex = gx + cos(theta) * bx_j - sin(theta) * by_j                 (endpoint in cells)
    ey = gy + sin(theta) * bx_j + cos(theta) * by_j
    out_i = sum_j  llf[floor(ey), floor(ex)]  if the endpoint is on the map else  off_map

One sin/cos per particle; the sensor mounting pose is folded into (bx, by) once per scan by
:class:`hybridloc.mcl.likelihood.LikelihoodField`. The arithmetic per beam is float32 (cos θ and sin θ in
float32, the pose in cells computed in float64 and rounded once per particle), as in ``hybridloc/bench/lf_ref.cpp``,
the C++ reference ``hybridloc bench mcl`` measures the kernel against (issue 18: float64 endpoints ran at
0.5-0.6 of its speed; 5e-4 cells of float32 round-off on a 6,000-cell map are far below a cell). The grid is
read **padded** (:func:`pad_field`: one row and one column of the off-map value below and left of the map),
so that a single int32 truncation and two unsigned compares give floor() and the bounds test of every
endpoint, with no float compare and no subtraction per beam, and an off-map endpoint reads the pad's corner
(index 0) instead of taking a branch. Each particle's beam cells are computed first, in a loop LLVM
vectorizes, and gathered after in four interleaved sums: 2x the speed of one loop that computes and gathers
beam by beam (100k particles x 60 beams: 6.5 against 13.5 ms on one thread of this machine).

The NumPy references do the same float32 arithmetic, but the compiled kernels may fuse a multiply-add, their
sums run in another order, and NumPy's float32 cos / sin may differ from the C library's by an ulp, so an
endpoint within a few float32 ulps of a cell boundary (about 1e-5 cells at 100 cells from the pose) can land on
the other side (tests/mcl/test_mcl_kernels.py allows 2e-4 cells and bounds the difference that can make).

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
           "log_likelihood_codes", "pad_field", "likelihood_codes_numba", "likelihood_codes_numba_serial",
           "likelihood_codes_numpy"]

#: LLVM fast-math flags of the kernels: all of ``fastmath=True`` but ``reassoc``, so that the compiler never
#: reorders the float32 sums: the serial and parallel builds then return the same bits (it would vectorize a
#: reduction differently in each), while the branch-free index loop still vectorizes.
FLAGS = {"nnan", "ninf", "nsz", "arcp", "contract", "afn"}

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


def pad_field(grid: np.ndarray, fill) -> np.ndarray:
    """The (H + 1, W + 1) C-contiguous copy of a per-cell grid (H, W) that the kernels read: row 0 and column
    0 hold ``fill`` (the off-map value; code 0 for coded fields), map cell (iy, ix) is at [iy + 1, ix + 1]."""
    grid = np.asarray(grid)
    out = np.empty((grid.shape[0] + 1, grid.shape[1] + 1), dtype=grid.dtype)
    out[0, :] = fill
    out[:, 0] = fill
    out[1:, 1:] = grid
    return out


@nb.njit(cache=True, fastmath=FLAGS, boundscheck=False, inline="always")
def _pose_in_cells(poses, i, origin_x, origin_y, inv_res):
    """The per-particle set-up of both likelihood kernels, float32: cos θ, sin θ (of θ rounded to float32) and
    the pose in cells plus one (gx + 1, gy + 1, computed in float64 and rounded; the shift of the padded grid)."""
    t = np.float32(poses[i, 2])
    return (math.cos(t), math.sin(t), np.float32((poses[i, 0] - origin_x) * inv_res + 1.0),
            np.float32((poses[i, 1] - origin_y) * inv_res + 1.0))


@nb.njit(cache=True, fastmath=FLAGS, boundscheck=False, inline="always")
def _beam_cells(poses, i, bx, by, w1, h1, origin_x, origin_y, inv_res, idx):
    """Flat indices into the padded grid of particle i's beam endpoints, written to ``idx`` (B,) uint32.

    int32() truncates toward zero, which is floor for x + 1 >= 0; every endpoint in [-1, 0) cells lands on
    the pad (row or column 0) and every one further below gives a negative int32, a huge uint32: off the
    map, and so is every one beyond the last row or column. An off-map endpoint gets index 0, the pad's
    corner, which holds the off-map value. So the cell is floor(ex), floor(ey) as in the NumPy reference, for
    any finite endpoint under 2^31 cells, and the loop has no branch: LLVM vectorizes it (8 beams a
    instruction with AVX2), and the gathers that follow run from a ready index list."""
    c, s, gx1, gy1 = _pose_in_cells(poses, i, origin_x, origin_y, inv_res)
    for j in range(bx.shape[0]):
        ux = nb.uint32(nb.int32(gx1 + (c * bx[j] - s * by[j])))
        uy = nb.uint32(nb.int32(gy1 + (s * bx[j] + c * by[j])))
        idx[j] = uy * w1 + ux if (ux < w1) & (uy < h1) else nb.uint32(0)


@nb.njit(cache=True, fastmath=FLAGS, boundscheck=False, inline="always")
def _gather_sum(flat, idx, zero):
    """Σ_j flat[idx[j]] in four interleaved accumulators of ``zero``'s type, summed (a0 + a1) + (a2 + a3): four
    independent loads and adds in flight instead of one chain (the gathers are the kernel's cost)."""
    a0 = a1 = a2 = a3 = zero
    n = idx.shape[0]
    j = 0
    while j + 4 <= n:
        a0 += flat[idx[j]]
        a1 += flat[idx[j + 1]]
        a2 += flat[idx[j + 2]]
        a3 += flat[idx[j + 3]]
        j += 4
    while j < n:
        a0 += flat[idx[j]]
        j += 1
    return (a0 + a1) + (a2 + a3)


@nb.njit(cache=True, fastmath=FLAGS, boundscheck=False, inline="always")
def _particle_sum(poses, i, bx, by, flat, w1, h1, origin_x, origin_y, inv_res, idx):
    """Σ_j llf at the beam endpoints of particle i (float32): one sin/cos, the B cells, then the gathers."""
    _beam_cells(poses, i, bx, by, w1, h1, origin_x, origin_y, inv_res, idx)
    return _gather_sum(flat, idx, np.float32(0.0))


@nb.njit(cache=True, fastmath=FLAGS, boundscheck=False, inline="always")
def _setup(bx, by, grid):
    """The beams as float32 and the padded grid's flat view and width / height (uint32)."""
    return (bx.astype(np.float32), by.astype(np.float32), grid.ravel(), nb.uint32(grid.shape[1]),
            nb.uint32(grid.shape[0]))


#: Particles per parallel work item (each item has its own index buffer).
BLOCK = 256


@nb.njit(cache=True)
def _check_pad(flat, off_map):
    """The kernels read an off-map endpoint's value from the pad's corner: it must be ``off_map``."""
    if flat.shape[0] >= 2**32:
        raise ValueError("likelihood kernels: the padded grid has 2^32 cells or more (uint32 indices)")
    if flat[0] != off_map:
        raise ValueError("likelihood kernels: the padded grid's corner [0, 0] must hold the off-map value "
                         "(build the grid with pad_field(grid, off_map))")


@nb.njit(cache=True, parallel=True, fastmath=FLAGS, boundscheck=False)
def likelihood_field_numba(poses, bx, by, llf, origin_x, origin_y, inv_res, off_map):
    """Sum of per-beam log-likelihoods (N,) float64.

    Args:
        poses: (N, 3) float64 particle poses (m, m, rad); must be finite.
        bx, by: (B,) beam endpoints in the robot frame, in cells (metres / resolution); used as float32.
        llf: (H + 1, W + 1) float32 padded log-likelihood grid (:func:`pad_field`): map cell (iy, ix) at
            [iy + 1, ix + 1], row 0 and column 0 the off-map value. C-contiguous, fewer than 2^32 cells.
        origin_x, origin_y: map origin (m); inv_res: 1 / resolution (cells per m).
        off_map: log-likelihood of an endpoint outside the map (float32); must be the pad's value.
    """
    bx32, by32, flat, w1, h1 = _setup(bx, by, llf)
    _check_pad(flat, np.float32(off_map))
    n = poses.shape[0]
    out = np.empty(n)
    for b in nb.prange((n + BLOCK - 1) // BLOCK):
        idx = np.empty(bx32.shape[0], np.uint32)
        for i in range(b * BLOCK, min(n, (b + 1) * BLOCK)):
            out[i] = _particle_sum(poses, i, bx32, by32, flat, w1, h1, origin_x, origin_y, inv_res, idx)
    return out


@nb.njit(cache=True, fastmath=FLAGS, boundscheck=False)
def likelihood_field_numba_serial(poses, bx, by, llf, origin_x, origin_y, inv_res, off_map):
    """Single-threaded twin of :func:`likelihood_field_numba` (same loop, same result).

    Chosen per size by timing both (:mod:`hybridloc.threadchoice`, ``LikelihoodFieldParams.parallel_min_evals:
    null``) or below a fixed ``parallel_min_evals``: on this shared 2-core machine an OpenMP region costs
    about 15 ms whenever the cores are busy with other processes, while 2k particles × 60 beams take 0.15 ms
    on one thread (hybridloc bench mcl). The per-particle code is the parallel kernel's, so the two return
    the same numbers bit for bit (tests/test_threadchoice.py).
    """
    bx32, by32, flat, w1, h1 = _setup(bx, by, llf)
    _check_pad(flat, np.float32(off_map))
    out = np.empty(poses.shape[0])
    idx = np.empty(bx32.shape[0], np.uint32)
    for i in range(poses.shape[0]):
        out[i] = _particle_sum(poses, i, bx32, by32, flat, w1, h1, origin_x, origin_y, inv_res, idx)
    return out


def _endpoint_cells_numpy(poses, bx, by, shape, origin_x, origin_y, inv_res):
    """The NumPy references' common part: beam endpoints of every pose as indices into the padded grid of
    ``shape`` (H + 1, W + 1), (N, B) each, in the kernels' float32 arithmetic.

    Returns (inside, ix, iy): bool mask of endpoints on the padded grid, and their indices (0 where outside).
    """
    f = np.float32
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    t = poses[:, 2].astype(f)
    c = np.cos(t)[:, None]
    s = np.sin(t)[:, None]
    gx = ((poses[:, 0] - origin_x) * inv_res + 1.0).astype(f)[:, None]
    gy = ((poses[:, 1] - origin_y) * inv_res + 1.0).astype(f)[:, None]
    bx = np.asarray(bx).astype(f)[None, :]
    by = np.asarray(by).astype(f)[None, :]
    ex = gx + (c * bx - s * by)
    ey = gy + (s * bx + c * by)
    h1, w1 = shape
    inside = (ex > -1.0) & (ex < w1) & (ey > -1.0) & (ey < h1)  # int32 truncation in [0, w1) <=> x in (-1, w1)
    ix = np.where(inside, np.trunc(np.where(inside, ex, 0.0)), 0.0).astype(np.int64)
    iy = np.where(inside, np.trunc(np.where(inside, ey, 0.0)), 0.0).astype(np.int64)
    return inside, ix, iy


def likelihood_field_numpy(poses, bx, by, llf, origin_x, origin_y, inv_res, off_map):
    """Plain NumPy reference of :func:`likelihood_field_numba` (same arguments, same result up to the order of
    the float32 sum, the fused multiply-adds the compiler may form and an ulp of float32 cos / sin: an endpoint
    within a few float32 ulps of a cell boundary may land on either side; see the module docstring)."""
    inside, ix, iy = _endpoint_cells_numpy(poses, bx, by, llf.shape, origin_x, origin_y, inv_res)
    vals = np.where(inside, llf[iy, ix], np.float32(off_map)).astype(np.float32)
    return vals.sum(axis=1, dtype=np.float64)


@nb.njit(cache=True, fastmath=FLAGS, boundscheck=False, inline="always")
def _particle_codes(poses, i, bx, by, flat, w1, h1, origin_x, origin_y, inv_res, idx):
    """Σ_j codes at the beam endpoints of particle i (int64, exact); off-map endpoints read the pad's code 0."""
    _beam_cells(poses, i, bx, by, w1, h1, origin_x, origin_y, inv_res, idx)
    return _gather_sum(flat, idx, nb.int64(0))


@nb.njit(cache=True, parallel=True, fastmath=FLAGS, boundscheck=False)
def likelihood_codes_numba(poses, bx, by, codes, origin_x, origin_y, inv_res, lo, step):
    """Sum of per-beam log-likelihoods (N,) float64 from a coded field: K·lo + step·Σ_j code_j.

    Args as :func:`likelihood_field_numba`, with ``codes`` the padded (H + 1, W + 1) uint8 / uint16 codes (pad
    code 0) instead of the float32 grid and ``lo`` (the value of code 0, also the off-map value) and ``step``
    (the value of one code).
    """
    bx32, by32, flat, w1, h1 = _setup(bx, by, codes)
    _check_pad(flat, 0)
    n = poses.shape[0]
    out = np.empty(n)
    k = float(bx.shape[0])
    for b in nb.prange((n + BLOCK - 1) // BLOCK):
        idx = np.empty(bx32.shape[0], np.uint32)
        for i in range(b * BLOCK, min(n, (b + 1) * BLOCK)):
            out[i] = k * lo + step * float(_particle_codes(poses, i, bx32, by32, flat, w1, h1, origin_x, origin_y,
                                                           inv_res, idx))
    return out


@nb.njit(cache=True, fastmath=FLAGS, boundscheck=False)
def likelihood_codes_numba_serial(poses, bx, by, codes, origin_x, origin_y, inv_res, lo, step):
    """Single-threaded twin of :func:`likelihood_codes_numba` (same loop, same result)."""
    bx32, by32, flat, w1, h1 = _setup(bx, by, codes)
    _check_pad(flat, 0)
    out = np.empty(poses.shape[0])
    k = float(bx.shape[0])
    idx = np.empty(bx32.shape[0], np.uint32)
    for i in range(poses.shape[0]):
        out[i] = k * lo + step * float(_particle_codes(poses, i, bx32, by32, flat, w1, h1, origin_x, origin_y,
                                                       inv_res, idx))
    return out


def likelihood_codes_numpy(poses, bx, by, codes, origin_x, origin_y, inv_res, lo, step):
    """Plain NumPy reference of :func:`likelihood_codes_numba` (same arguments, same result up to endpoints
    within a few float32 ulps of a cell boundary, as :func:`likelihood_field_numpy`)."""
    inside, ix, iy = _endpoint_cells_numpy(poses, bx, by, codes.shape, origin_x, origin_y, inv_res)
    q = np.where(inside, codes[iy, ix], 0).astype(np.int64).sum(axis=1)
    return float(bx.shape[0]) * lo + step * q.astype(np.float64)
