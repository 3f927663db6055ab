"""KLD-sampling (Fox 2003): how many particles approximate the posterior to within ε (KL) w.p. 1-δ.

    n(k) = (k - 1) / (2ε) · (1 - 2 / (9(k - 1)) + sqrt(2 / (9(k - 1))) · z_{1-δ})³

where k is the number of histogram bins (x, y, θ) holding at least one particle.

:func:`kld_resample` is the sequential algorithm of Fox's table 1 (and of amcl's ``pf_update_resample``):
particles are drawn one at a time, independently in proportion to their weights, each bin is counted the
first time a draw lands in it (an open-addressing hash set), and drawing stops as soon as the count reaches
n(k) and ``min_particles`` (or ``max_particles``). Its cost is that of the particles it keeps, never of
``max_particles``: the vectorized form used before (resample ``max_particles`` candidates, shuffle them,
count the bins of every prefix with a sort) cost 240 ms a step with a 1M maximum even when 2,000 particles
were kept (``hybridloc bench globalloc``). :func:`kld_prefix_size` is that prefix rule on a given sequence,
kept as the reference the sampler is tested against.
"""

from __future__ import annotations

import math
from statistics import NormalDist

import numba as nb
import numpy as np

from hybridloc.mcl.params import KLDParams

__all__ = ["kld_bound", "bin_keys", "kld_prefix_size", "kld_resample"]


def kld_bound(k, epsilon: float = 0.05, delta_quantile: float = 0.99) -> np.ndarray:
    """n(k) for bin counts k (any shape, int): required particles (float; 0 for k <= 1, as Fox)."""
    k = np.asarray(k, dtype=np.float64)
    z = NormalDist().inv_cdf(delta_quantile)
    km1 = np.maximum(k - 1.0, 1.0)
    b = 2.0 / (9.0 * km1)
    n = km1 / (2.0 * epsilon) * (1.0 - b + np.sqrt(b) * z) ** 3
    return np.where(k <= 1, 0.0, np.ceil(n))


def bin_keys(poses: np.ndarray, bin_x_m: float, bin_y_m: float, bin_theta_rad: float) -> np.ndarray:
    """One int64 key per pose (N,) identifying its (x, y, θ) histogram bin."""
    ix = np.floor(poses[:, 0] / bin_x_m).astype(np.int64)
    iy = np.floor(poses[:, 1] / bin_y_m).astype(np.int64)
    it = np.floor((poses[:, 2] + math.pi) / bin_theta_rad).astype(np.int64)
    # 2^21 bins per axis (about 1000 km at 0.5 m): plenty, and the packing cannot overflow int64
    return ((ix & 0x1FFFFF) << 42) | ((iy & 0x1FFFFF) << 21) | (it & 0x1FFFFF)


def kld_prefix_size(poses: np.ndarray, params: KLDParams) -> int:
    """Length of the shortest prefix of ``poses`` (M, 3) whose size reaches n(k of the prefix).

    ``poses`` must be in random order (shuffled resampled candidates). Clipped to
    [min_particles, min(max_particles, M)].
    """
    m = poses.shape[0]
    if m == 0:
        return 0
    keys = bin_keys(poses, params.bin_x_m, params.bin_y_m, params.bin_theta_rad)
    _, first = np.unique(keys, return_index=True)
    new_bin = np.zeros(m, dtype=np.int64)
    new_bin[first] = 1
    k = np.cumsum(new_bin)  # bins occupied by the first i+1 samples
    need = kld_bound(k, params.epsilon, params.delta_quantile)
    size = np.arange(1, m + 1)
    ok = np.nonzero((size >= need) & (size >= params.min_particles))[0]  # Fox: until n >= n_chi and n_min
    n = int(ok[0]) + 1 if ok.size else m
    return int(min(max(n, params.min_particles), params.max_particles, m))


_EMPTY = np.iinfo(np.int64).min  # a free slot of the hash set (no packed key has the sign bit set)


@nb.njit(cache=True, inline="always")
def _key(poses, j, bx, by, bt):
    """:func:`bin_keys` of pose j, the same arithmetic."""
    ix = np.int64(math.floor(poses[j, 0] / bx))
    iy = np.int64(math.floor(poses[j, 1] / by))
    it = np.int64(math.floor((poses[j, 2] + math.pi) / bt))
    return ((ix & 0x1FFFFF) << 42) | ((iy & 0x1FFFFF) << 21) | (it & 0x1FFFFF)


@nb.njit(cache=True)
def _insert(table, key):
    """Put ``key`` in the open-addressing set ``table`` (size a power of 2); True when it was new."""
    mask = table.shape[0] - 1
    h = np.uint64(key) * np.uint64(0x9E3779B97F4A7C15)
    slot = np.int64(h >> np.uint64(40)) & mask
    while True:
        v = table[slot]
        if v == key:
            return False
        if v == _EMPTY:
            table[slot] = key
            return True
        slot = (slot + 1) & mask


@nb.njit(cache=True)
def _grown(table):
    """The set in a table twice the size."""
    new = np.full(2 * table.shape[0], _EMPTY, dtype=np.int64)
    for v in table:
        if v != _EMPTY:
            _insert(new, v)
    return new


@nb.njit(cache=True)
def _guide(cdf):
    """Guide table (N,) of a CDF (N,) ending at 1: guide[g] = the first j with cdf[j] > g / N. A draw u then
    starts at guide[floor(u N)] and steps forward at most a few entries (Chen and Asau 1974): one or two cache
    misses per draw where a binary search over a 1M-entry CDF takes twenty (600 against 60 ms for 1M draws)."""
    n = cdf.shape[0]
    guide = np.empty(n, dtype=np.int64)
    j = 0
    for g in range(n):
        t = g / n
        while j < n - 1 and cdf[j] <= t:
            j += 1
        guide[g] = j
    return guide


@nb.njit(cache=True)
def _kld_draws(cdf, guide, u, poses, out, n, k, table, bx, by, bt, eps, z, n_min, n_max):
    """Fox's loop over the uniforms ``u`` (in order): draw j = the first index with cdf[j] > u_i (from the guide
    table, :func:`_guide`), append poses[j] to ``out`` at n, count its bin; stop when n >= n(k) and n >= n_min,
    or n = n_max. Returns (n, k, table, done); k = -1 (not done) once n(k) >= n_max: then no further bin can
    change the count, and the caller draws the rest in bulk."""
    last = cdf.shape[0] - 1
    m = cdf.shape[0]
    for i in range(u.shape[0]):
        j = guide[min(int(u[i] * m), last)]
        while j < last and cdf[j] <= u[i]:
            j += 1
        out[n, 0] = poses[j, 0]
        out[n, 1] = poses[j, 1]
        out[n, 2] = poses[j, 2]
        n += 1
        if _insert(table, _key(poses, j, bx, by, bt)):
            k += 1
            if 2 * k > table.shape[0]:
                table = _grown(table)
        need = 0.0
        if k > 1:
            b = 2.0 / (9.0 * (k - 1))
            need = math.ceil((k - 1) / (2.0 * eps) * (1.0 - b + math.sqrt(b) * z) ** 3)
        if (n >= need and n >= n_min) or n >= n_max:
            return n, k, table, True
        if need >= n_max:  # more bins cannot change the outcome: the rest in bulk (:func:`_bulk_draws`)
            return n, -1, table, False
    return n, k, table, False


@nb.njit(cache=True)
def _bulk_draws(cdf, u_sorted, poses, out, n):
    """out[n + i] = the pose of the first j with cdf[j] > u_sorted[i], for increasing uniforms: one merge."""
    last = cdf.shape[0] - 1
    j = 0
    for i in range(u_sorted.shape[0]):
        while j < last and cdf[j] <= u_sorted[i]:
            j += 1
        out[n + i, 0] = poses[j, 0]
        out[n + i, 1] = poses[j, 1]
        out[n + i, 2] = poses[j, 2]


def kld_resample(poses: np.ndarray, weights: np.ndarray, rng: np.random.Generator, params: KLDParams) -> np.ndarray:
    """KLD-sampling (Fox 2003 table 1): new poses (n, 3), drawn independently in proportion to ``weights`` (N,)
    (normalized or not, >= 0, not all 0) one at a time until their count reaches the KLD bound of the bins they
    occupy and ``min_particles``, or ``max_particles``.

    The uniforms come from ``rng`` in chunks (first ``min_particles``, then as many as drawn so far), so the
    same seed gives the same set. The i-th draw is the first pose whose cumulative weight exceeds the i-th
    uniform: the set is that of :func:`kld_prefix_size` applied to the same sequence of draws. Once the bins
    counted make n(k) >= ``max_particles`` no later draw can change the count, and the remaining draws are made
    at once as sorted independent uniforms (the normalized partial sums of exponentials: the order statistics of
    as many uniforms), merged with the weights in one pass: the same distribution of the set as one draw at a
    time, in index order (60 instead of 130 ms for 1M draws from 1M particles spread over a building).
    """
    w = np.asarray(weights, dtype=np.float64)
    c = np.cumsum(w)
    if not (math.isfinite(c[-1]) and c[-1] > 0):  # no usable weight: equal weights
        c = np.arange(1.0, w.shape[0] + 1.0)
    c /= c[-1]
    c[-1] = 1.0
    poses = np.ascontiguousarray(poses, dtype=np.float64)
    n_min, n_max = int(params.min_particles), int(params.max_particles)
    out = np.empty((n_max, 3))  # pages are touched only as far as it is filled
    table = np.full(1024, _EMPTY, dtype=np.int64)
    z = NormalDist().inv_cdf(params.delta_quantile)
    guide = _guide(c)
    n, k, done = 0, 0, False
    while not done:
        chunk = min(n_max - n, max(n_min - n, n, 256))
        n, k, table, done = _kld_draws(c, guide, rng.random(chunk), poses, out, n, k, table, float(params.bin_x_m),
                                       float(params.bin_y_m), float(params.bin_theta_rad), float(params.epsilon),
                                       z, n_min, n_max)
        if k < 0:  # the count is n_max now: the other draws as sorted uniforms (spacings of exponentials), merged
            r = n_max - n
            s = np.cumsum(rng.standard_exponential(r + 1))
            _bulk_draws(c, s[:r] / s[r], poses, out, n)
            n, done = n_max, True
    return out[:n]
