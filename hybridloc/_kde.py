"""Numba kernel: log of a weighted Gaussian kernel density on SE(2) poses (heading difference wrapped).

Serial on purpose: at the sizes used (2k x 128) an OpenMP region costs more than the work here.
Used by the hybrid localizer's mixture proposal (the predicted prior π of
:meth:`hybridloc.hybrid.HybridLocalizer._inject`). A NumPy reference lives in the tests.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np


@nb.njit(cache=True)
def log_kde_se2(x, ref, ref_logw, h):
    """log Σ_k w_k N(x_i; ref_k, diag(h²)) for x (N, 3), ref (K, 3), normalized log-weights (K,), h (3,).

    Returns (N,) float64; -inf where every kernel underflows.
    """
    n = x.shape[0]
    k = ref.shape[0]
    out = np.empty(n)
    norm = -(math.log(h[0]) + math.log(h[1]) + math.log(h[2])) - 1.5 * math.log(2.0 * math.pi)
    two_pi = 2.0 * math.pi
    for i in range(n):
        m = -np.inf
        terms = np.empty(k)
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
            out[i] = -np.inf
            continue
        s = 0.0
        for j in range(k):
            s += math.exp(terms[j] - m)
        out[i] = m + math.log(s) + norm
    return out
