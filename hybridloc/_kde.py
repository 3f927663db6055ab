"""Numba kernel: log of a weighted Gaussian kernel density on SE(2) poses (heading difference wrapped).

Used by the hybrid localizer's mixture proposal (the predicted prior π of
:meth:`hybridloc.hybrid.HybridLocalizer._inject`). Serial below ``PARALLEL_MIN_PAIRS`` pose-kernel
pairs (at 2k x 64 an OpenMP region costs more than the work), parallel over poses above it
(20k particles x 64 kernels: the injection step went from 26 to 19 ms on 2 cores in
``hybridloc bench hybrid``). Each pose's value is
computed by the same operations in the same order either way, so both give bit-identical results.
A NumPy reference lives in the tests.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

PARALLEL_MIN_PAIRS = 400_000


@nb.njit(cache=True, inline="always")
def _row(x, i, ref, ref_logw, h, norm, terms):
    k = ref.shape[0]
    two_pi = 2.0 * math.pi
    m = -np.inf
    for j in range(k):
        dx = (x[i, 0] - ref[j, 0]) / h[0]
        dy = (x[i, 1] - ref[j, 1]) / h[1]
        da = x[i, 2] - ref[j, 2]
        da = (da + math.pi) % two_pi - math.pi
        da /= h[2]
        t = ref_logw[j] - 0.5 * (dx * dx + dy * dy + da * da)
        terms[j] = t
        if t > m:
            m = t
    if m == -np.inf:
        return -np.inf
    s = 0.0
    for j in range(k):
        s += math.exp(terms[j] - m)
    return m + math.log(s) + norm


@nb.njit(cache=True)
def _log_kde_serial(x, ref, ref_logw, h):
    n = x.shape[0]
    out = np.empty(n)
    norm = -(math.log(h[0]) + math.log(h[1]) + math.log(h[2])) - 1.5 * math.log(2.0 * math.pi)
    terms = np.empty(ref.shape[0])
    for i in range(n):
        out[i] = _row(x, i, ref, ref_logw, h, norm, terms)
    return out


@nb.njit(cache=True, parallel=True)
def _log_kde_parallel(x, ref, ref_logw, h):
    n = x.shape[0]
    out = np.empty(n)
    norm = -(math.log(h[0]) + math.log(h[1]) + math.log(h[2])) - 1.5 * math.log(2.0 * math.pi)
    for i in nb.prange(n):
        terms = np.empty(ref.shape[0])
        out[i] = _row(x, i, ref, ref_logw, h, norm, terms)
    return out


def log_kde_se2(x, ref, ref_logw, h, parallel: bool | None = None):
    """log Σ_k w_k N(x_i; ref_k, diag(h²)) for x (N, 3), ref (K, 3), normalized log-weights (K,), h (3,).

    Returns (N,) float64; -inf where every kernel underflows. ``parallel`` None picks the parallel
    kernel when N * K >= PARALLEL_MIN_PAIRS.
    """
    if parallel is None:
        parallel = x.shape[0] * ref.shape[0] >= PARALLEL_MIN_PAIRS
    return (_log_kde_parallel if parallel else _log_kde_serial)(x, ref, ref_logw, h)
