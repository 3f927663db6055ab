"""Torch-free helpers of the mixture-density pose head (docs/network_modes.md): the spread-out start of
the mode means and the two collapse measures the training log and the evaluation report.

- :func:`kmeans_centres`: K centres of the training positions (farthest-point start, then Lloyd's
  iterations), the initial mode means, so that the modes start over different parts of the map.
- :func:`weight_entropy`: entropy (nats) of each frame's mixture weights; 0 = one mode takes all.
- :func:`mode_spread`: mean pairwise distance of a frame's K mode means (units of the input); 0 = the
  modes sit on one another (collapsed onto one place).
"""

from __future__ import annotations

import numpy as np

from hybridloc.errors import InputError

__all__ = ["kmeans_centres", "weight_entropy", "mode_spread", "usage_entropy_np"]


def kmeans_centres(xy, k: int, iters: int = 25) -> np.ndarray:
    """K centres (K, 2) of the points xy (N, 2), deterministic (no random draw).

    The first centre is the point nearest the mean, each next one the point farthest from those chosen
    (farthest-point start); then ``iters`` Lloyd iterations (a centre without points stays put). Fewer than
    K distinct points give repeated centres.
    """
    pts = np.asarray(xy, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] == 0 or not np.all(np.isfinite(pts)):
        raise InputError(f"kmeans_centres: expected finite points (N >= 1, 2), got shape {pts.shape}")
    if k < 1:
        raise InputError(f"kmeans_centres: k must be >= 1, got {k}")
    idx = [int(np.argmin(((pts - pts.mean(0)) ** 2).sum(1)))]
    d2 = ((pts - pts[idx[0]]) ** 2).sum(1)
    for _ in range(1, k):
        idx.append(int(np.argmax(d2)))
        d2 = np.minimum(d2, ((pts - pts[idx[-1]]) ** 2).sum(1))
    c = pts[idx].copy()
    for _ in range(iters):
        lab = np.argmin(((pts[:, None] - c[None]) ** 2).sum(2), axis=1)
        new = c.copy()
        for j in range(k):
            sel = lab == j
            if sel.any():
                new[j] = pts[sel].mean(0)
        if np.array_equal(new, c):
            break
        c = new
    return c


def weight_entropy(w) -> np.ndarray:
    """Entropy −Σ_k w_k log w_k (nats) per frame (N,) of weights w (N, K) (rows summing to 1); in [0, log K]."""
    w = np.asarray(w, dtype=np.float64)
    if w.ndim != 2:
        raise InputError(f"weight_entropy: expected weights (N, K), got shape {w.shape}")
    return 0.0 - (w * np.log(np.clip(w, 1e-300, None))).sum(1)  # 0.0 - x: no -0.0 for one-hot rows


def usage_entropy_np(w) -> float:
    """Entropy (nats) of the mean weights over frames, w (N, K): low when few modes take every frame."""
    w = np.asarray(w, dtype=np.float64)
    if w.ndim != 2 or w.shape[0] == 0:
        raise InputError(f"usage_entropy_np: expected weights (N >= 1, K), got shape {w.shape}")
    return float(weight_entropy(w.mean(0, keepdims=True))[0])


def mode_spread(means) -> np.ndarray:
    """Mean pairwise distance (N,) of each frame's K mode means, means (N, K, 2) (0 for K = 1)."""
    m = np.asarray(means, dtype=np.float64)
    if m.ndim != 3 or m.shape[2] != 2:
        raise InputError(f"mode_spread: expected means (N, K, 2), got shape {m.shape}")
    k = m.shape[1]
    if k < 2:
        return np.zeros(m.shape[0])
    d = np.sqrt(((m[:, :, None] - m[:, None]) ** 2).sum(-1))  # N, K, K
    return d.sum((1, 2)) / (k * (k - 1))
