"""The numba kernels of the particle-set estimate (:mod:`hybridloc.mcl.cluster`): the (x, y, θ) bins of the
particles, the dense bin index (each particle's occupied bin and each bin's weight), the heaviest label and the
members' weighted statistics.

The N-sized passes run over eight fixed chunks of the particles (as slices looped from 0), serial or parallel as
measured (:data:`INDEX_THREADS`, :data:`STATS_THREADS`); the partial sums are added in chunk order, so both
builds give the same bits.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hybridloc.threadchoice import ThreadChoice
from hybridloc.vecmath import FLAGS, sincos

__all__ = ["INDEX_THREADS", "STATS_THREADS", "bin_bounds", "bin_cells", "dense_index", "heaviest_label", "member_stats"]


@nb.njit(cache=True, inline="always")
def _bin_of(poses, i, bin_xy_m, bin_theta_rad, n_theta):
    """Bin (ix, iy, iθ) of particle i: floor of x and y times 1 / bin size, of θ + π times 1 / θ bin (clipped).
    Multiplied by the reciprocals, not divided (a division costs several multiplications' time): a pose within
    an ulp of a bin edge may fall on either side of it, as with any rounding."""
    return _bin_xyt(poses[i, 0], poses[i, 1], poses[i, 2], 1.0 / bin_xy_m, 1.0 / bin_theta_rad, n_theta)


@nb.njit(cache=True, inline="always")
def _bin_xyt(x, y, t, inv_xy, inv_t, n_theta):
    c2 = int(math.floor((t + math.pi) * inv_t))
    return int(math.floor(x * inv_xy)), int(math.floor(y * inv_xy)), min(max(c2, 0), n_theta - 1)


@nb.njit(cache=True)
def bin_cells(poses, bin_xy_m, bin_theta_rad, n_theta):
    """Bin indices (N, 3) int64 (ix, iy, itheta) and their per-axis minimum (3,) and maximum (3,)."""
    n = poses.shape[0]
    out = np.empty((n, 3), dtype=np.int64)
    for i in range(n):
        out[i, 0], out[i, 1], out[i, 2] = _bin_of(poses, i, bin_xy_m, bin_theta_rad, n_theta)
    lo, hi = bin_bounds(poses, bin_xy_m, bin_theta_rad, n_theta)
    return out, lo, hi


@nb.njit(cache=True, fastmath={"nnan", "ninf", "nsz"})
def bin_bounds(poses, bin_xy_m, bin_theta_rad, n_theta):
    """The per-axis minimum (3,) and maximum (3,) of the particles' bins, without storing the bins: the bins of
    the smallest and largest x, y and θ (binning is monotonic), from min / max reductions the compiler
    vectorizes. Poses must be finite (the localizer's are)."""
    x0 = x1 = poses[0, 0]
    y0 = y1 = poses[0, 1]
    t0 = t1 = poses[0, 2]
    for i in range(poses.shape[0]):
        x0, x1 = min(x0, poses[i, 0]), max(x1, poses[i, 0])
        y0, y1 = min(y0, poses[i, 1]), max(y1, poses[i, 1])
        t0, t1 = min(t0, poses[i, 2]), max(t1, poses[i, 2])
    inv_xy, inv_t = 1.0 / bin_xy_m, 1.0 / bin_theta_rad
    a = _bin_xyt(x0, y0, t0, inv_xy, inv_t, n_theta)
    b = _bin_xyt(x1, y1, t1, inv_xy, inv_t, n_theta)
    lo = np.empty(3, dtype=np.int64)
    hi = np.empty(3, dtype=np.int64)
    lo[0], lo[1], lo[2] = a
    hi[0], hi[1], hi[2] = b
    return lo, hi


#: the statistics passes run over this many fixed chunks of the particles, summed in chunk order: the serial and
#: the parallel build add the same numbers in the same order (the same bits), whatever the thread count
_CHUNKS = 8


@nb.njit(cache=True, fastmath=FLAGS, boundscheck=False)
def _moments1(poses, w, bin_label, inv, best, members, lo, hi, out):
    """Particles lo..hi-1: members[i] = (bin label == best), and out[:6] = Σ w, Σ w x, Σ w y, Σ w sin θ,
    Σ w cos θ, count over the members (sin and cos by :func:`hybridloc.vecmath.sincos`)."""
    sw = sx = sy = ss = sc = 0.0
    cnt = 0
    # slices looped from 0: numba checks an index that could be negative (a loop from lo) for wrap-around
    p, w, inv, members = poses[lo:hi], w[lo:hi], inv[lo:hi], members[lo:hi]
    for i in range(p.shape[0]):
        m = bin_label[inv[i]] == best
        members[i] = m
        if m:
            wi = w[i]
            sn, cs = sincos(p[i, 2])
            sw += wi
            sx += wi * p[i, 0]
            sy += wi * p[i, 1]
            ss += wi * sn
            sc += wi * cs
            cnt += 1
    out[0], out[1], out[2], out[3], out[4], out[5] = sw, sx, sy, ss, sc, float(cnt)


@nb.njit(cache=True, fastmath=FLAGS, boundscheck=False)
def _moments2(poses, w, members, uniform, m0, m1, m2, lo, hi, out):
    """Particles lo..hi-1: out[:6] = the six sums of w d_r d_c (r <= c) over the members, d = pose - mean with the
    θ residual wrapped into (-π, π] (w = 1 with ``uniform``)."""
    c00 = c01 = c02 = c11 = c12 = c22 = 0.0
    p, w, members = poses[lo:hi], w[lo:hi], members[lo:hi]  # slices from 0, as in _moments1
    for i in range(p.shape[0]):
        if members[i]:
            wi = 1.0 if uniform else w[i]
            d0 = p[i, 0] - m0
            d1 = p[i, 1] - m1
            a = p[i, 2] - m2
            while a > math.pi:
                a -= 2.0 * math.pi
            while a <= -math.pi:
                a += 2.0 * math.pi
            w0, w1 = wi * d0, wi * d1
            c00 += w0 * d0
            c01 += w0 * d1
            c02 += w0 * a
            c11 += w1 * d1
            c12 += w1 * a
            c22 += wi * a * a
    out[0], out[1], out[2], out[3], out[4], out[5] = c00, c01, c02, c11, c12, c22


@nb.njit(cache=True)
def _stats_serial(poses, w, bin_label, inv, best, members, second, m, part):
    """One of the two passes (``second``: the covariance about m (3,)) over the fixed chunks, into part (C, 6)."""
    n = poses.shape[0]
    for c in range(part.shape[0]):
        lo, hi = c * n // part.shape[0], (c + 1) * n // part.shape[0]
        if second:
            _moments2(poses, w, members, best < 0, m[0], m[1], m[2], lo, hi, part[c])
        else:
            _moments1(poses, w, bin_label, inv, best, members, lo, hi, part[c])


@nb.njit(cache=True, parallel=True)
def _stats_parallel(poses, w, bin_label, inv, best, members, second, m, part):
    """Multi-threaded twin of :func:`_stats_serial` (the same chunks by the same functions: bit-identical)."""
    n = poses.shape[0]
    for c in nb.prange(part.shape[0]):
        lo, hi = c * n // part.shape[0], (c + 1) * n // part.shape[0]
        if second:
            _moments2(poses, w, members, best < 0, m[0], m[1], m[2], lo, hi, part[c])
        else:
            _moments1(poses, w, bin_label, inv, best, members, lo, hi, part[c])


#: the measured serial / parallel choice of the estimate's statistics passes (from 20k particles)
STATS_THREADS = ThreadChoice("estimate statistics", floor=20_000)


def member_stats(poses, w, bin_label, inv, best, members):
    """Weighted mean (circular θ) and covariance (3, 3) of the particles whose bin has label ``best`` (particle
    i's bin inv[i]); ``members`` (N,) bool is filled with who they are. Two passes (the sums, then the
    covariance about the mean), each over :data:`_CHUNKS` fixed chunks summed in order, serial or parallel as
    measured (:data:`STATS_THREADS`; the same bits either way). All member weights 0: equal weights."""
    n = poses.shape[0]
    part = np.zeros((_CHUNKS, 6))
    m = np.zeros(3)
    STATS_THREADS.run(n, _stats_serial, _stats_parallel, poses, w, bin_label, inv, best, members, False, m, part)
    sums = _ordered_sum(part)
    sw, sx, sy, ss, sc, cnt = sums
    uniform = not (sw > 0.0)
    if uniform:  # all member weights zero: equal weights (rare: the pass again with unit weights)
        STATS_THREADS.run(n, _stats_serial, _stats_parallel, poses, members.astype(np.float64), bin_label, inv,
                          best, members, False, m, part)
        sw, sx, sy, ss, sc, cnt = _ordered_sum(part)
        sw = cnt
    m[0] = sx / sw
    m[1] = sy / sw
    m[2] = math.atan2(ss, sc) if (ss != 0.0 or sc != 0.0) else 0.0
    if m[2] <= -math.pi:
        m[2] = math.pi
    # the covariance pass; best < 0 tells it to use unit weights (members are already marked)
    STATS_THREADS.run(n, _stats_serial, _stats_parallel, poses, w, bin_label, inv, -1 if uniform else best,
                      members, True, m, part)
    c00, c01, c02, c11, c12, c22 = _ordered_sum(part)
    cov = np.array([[c00, c01, c02], [c01, c11, c12], [c02, c12, c22]]) / sw
    return m, cov


def _ordered_sum(part: np.ndarray) -> list[float]:
    """The column sums of part (C, 6), chunk by chunk in order (the same bits for both builds)."""
    tot = [0.0] * part.shape[1]
    for row in part.tolist():
        for k, v in enumerate(row):
            tot[k] += v
    return tot


@nb.njit(cache=True, boundscheck=False)
def _dense_keys(p, keys, pos, lo, s1, s2, inv_xy, inv_t, n_theta):
    """Bin keys of the particles p (n, 3) (a chunk, as a slice) into keys (n,); their bins marked 0 in pos."""
    for i in range(p.shape[0]):
        c0, c1, c2 = _bin_xyt(p[i, 0], p[i, 1], p[i, 2], inv_xy, inv_t, n_theta)
        k = ((c0 - lo[0]) * s1 + (c1 - lo[1])) * s2 + (c2 - lo[2])
        keys[i] = k
        if pos[k] != 0:  # written once per bin, not per particle: two threads writing the same few bins' cache
            pos[k] = 0  # lines would pass them back and forth (chunks may both mark a bin: the same value)


@nb.njit(cache=True, boundscheck=False)
def _dense_ranks(keys, pos, inv):
    """inv = pos[keys] for a chunk (slices): each particle's bin rank."""
    for i in range(keys.shape[0]):
        inv[i] = pos[keys[i]]


@nb.njit(cache=True, boundscheck=False)
def _dense_bins(pos, lo, s1, s2, size):
    """Rank the marked bins of pos in key order (unmarked: -1): the occupied bins uniq (K, 3)."""
    m = 0
    for k in range(size):
        if pos[k] == 0:
            pos[k] = m
            m += 1
        else:
            pos[k] = -1
    uniq = np.empty((m, 3), dtype=np.int64)
    j = 0
    for k in range(size):
        if pos[k] >= 0:
            uniq[j, 0] = k // (s1 * s2) + lo[0]
            uniq[j, 1] = (k // s2) % s1 + lo[1]
            uniq[j, 2] = k % s2 + lo[2]
            j += 1
    return uniq


@nb.njit(cache=True, boundscheck=False)
def _bin_weights(inv, w, m):
    """The weight w (N,) of each of the m bins, summed in particle order."""
    bin_w = np.zeros(m)
    for i in range(inv.shape[0]):
        bin_w[inv[i]] += w[i]
    return bin_w


@nb.njit(cache=True, boundscheck=False)
def _dense_index_serial(poses, w, bin_xy_m, bin_theta_rad, n_theta, lo, shape):
    """The occupied bins of the dense path: inv (N,) the rank of each particle's bin among the occupied bins in
    key order (key = (ix * ny + iy) * nθ + iθ over the bounding box ``lo``, ``shape`` of the bins), uniq (K, 3)
    those bins, and bin_w (K,) the weight w (N,) of each bin (summed in particle order). The particle passes run
    over :data:`_CHUNKS` fixed chunks (as slices), the bin weights in one serial pass: the same result from
    :func:`_dense_index_parallel`."""
    s1, s2 = shape[1], shape[2]
    n = poses.shape[0]
    keys = np.empty(n, dtype=np.int64)
    pos = np.full(shape[0] * s1 * s2, -1, dtype=np.int64)
    inv_xy, inv_t = 1.0 / bin_xy_m, 1.0 / bin_theta_rad
    for c in range(_CHUNKS):
        a, b = c * n // _CHUNKS, (c + 1) * n // _CHUNKS
        _dense_keys(poses[a:b], keys[a:b], pos, lo, s1, s2, inv_xy, inv_t, n_theta)
    uniq = _dense_bins(pos, lo, s1, s2, pos.shape[0])
    inv = np.empty(n, dtype=np.int64)
    for c in range(_CHUNKS):
        a, b = c * n // _CHUNKS, (c + 1) * n // _CHUNKS
        _dense_ranks(keys[a:b], pos, inv[a:b])
    return inv, uniq, _bin_weights(inv, w, uniq.shape[0])


@nb.njit(cache=True, boundscheck=False, parallel=True)
def _dense_index_parallel(poses, w, bin_xy_m, bin_theta_rad, n_theta, lo, shape):
    """Multi-threaded twin of :func:`_dense_index_serial` (the same chunks, the same result)."""
    s1, s2 = shape[1], shape[2]
    n = poses.shape[0]
    keys = np.empty(n, dtype=np.int64)
    pos = np.full(shape[0] * s1 * s2, -1, dtype=np.int64)
    inv_xy, inv_t = 1.0 / bin_xy_m, 1.0 / bin_theta_rad
    for c in nb.prange(_CHUNKS):
        a, b = c * n // _CHUNKS, (c + 1) * n // _CHUNKS
        _dense_keys(poses[a:b], keys[a:b], pos, lo, s1, s2, inv_xy, inv_t, n_theta)
    uniq = _dense_bins(pos, lo, s1, s2, pos.shape[0])
    inv = np.empty(n, dtype=np.int64)
    for c in nb.prange(_CHUNKS):
        a, b = c * n // _CHUNKS, (c + 1) * n // _CHUNKS
        _dense_ranks(keys[a:b], pos, inv[a:b])
    return inv, uniq, _bin_weights(inv, w, uniq.shape[0])


#: the measured serial / parallel choice of the dense bin index (from 20k particles)
INDEX_THREADS = ThreadChoice("estimate bin index", floor=20_000)


def dense_index(poses, w, bin_xy_m, bin_theta_rad, n_theta, lo, shape):
    """:func:`_dense_index_serial` or its parallel twin, as measured (:data:`INDEX_THREADS`)."""
    return INDEX_THREADS.run(poses.shape[0], _dense_index_serial, _dense_index_parallel, poses, w, bin_xy_m,
                             bin_theta_rad, n_theta, lo, shape)


@nb.njit(cache=True, boundscheck=False)
def heaviest_label(bin_w, bin_label, n_lab):
    """The heaviest cluster of labelled bins (labels in [0, n_lab), not necessarily all used; every bin holds a
    particle): its label and total weight, from the bins' weights bin_w (K,) summed per label in bin order;
    ties go to the lowest label."""
    tot = np.zeros(n_lab)
    used = np.zeros(n_lab, dtype=np.bool_)
    for b in range(bin_w.shape[0]):
        tot[bin_label[b]] += bin_w[b]
        used[bin_label[b]] = True
    best = -1
    for c in range(n_lab):
        if used[c] and (best < 0 or tot[c] > tot[best]):
            best = c
    return best, tot[best]
