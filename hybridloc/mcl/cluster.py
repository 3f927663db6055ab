"""Estimate of a particle set: mean and covariance of its heaviest cluster.

Particles are binned on (x, y, θ) (default 0.5 m × 0.5 m × 10°); occupied bins that touch
(26-neighbourhood, θ wrapping around at ±π) form a cluster (scipy.ndimage.label over the bounding
box of the occupied bins). The cluster with the largest total weight gives the estimate: the
weighted mean of x and y, the weighted circular mean of θ, and the weighted covariance with θ
residuals wrapped around that mean (symmetric positive semi-definite by construction).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hybridloc.geometry import angle_diff, circular_mean

__all__ = ["ClusterEstimate", "heaviest_cluster", "weighted_mean_cov"]


@dataclass
class ClusterEstimate:
    """pose (3,), cov (3, 3), weight of the cluster (fraction of the total), member mask (N,), count."""

    pose: np.ndarray
    cov: np.ndarray
    weight: float
    members: np.ndarray
    n_clusters: int


def weighted_mean_cov(poses: np.ndarray, weights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Weighted mean (3,) (circular for θ) and covariance (3, 3) of poses (N, 3), weights (N,) >= 0."""
    w = np.asarray(weights, dtype=np.float64)
    s = w.sum()
    w = np.full(w.shape, 1.0 / w.shape[0]) if not (np.isfinite(s) and s > 0) else w / s
    mean = np.empty(3)
    mean[:2] = w @ poses[:, :2]
    t = circular_mean(poses[:, 2], w)
    mean[2] = 0.0 if not np.isfinite(t) else t  # no mean direction (balanced angles): take 0
    d = np.empty_like(poses)
    d[:, :2] = poses[:, :2] - mean[:2]
    d[:, 2] = angle_diff(poses[:, 2], mean[2])
    cov = (d * w[:, None]).T @ d
    cov = 0.5 * (cov + cov.T)
    return mean, cov


def _label_bins(cells: np.ndarray, n_theta: int) -> np.ndarray:
    """Connected-component label (K,) of the occupied bins ``cells`` (K, 3) = (ix, iy, it)."""
    from scipy import ndimage

    lo = cells.min(axis=0)
    c = cells - lo
    shape = tuple(int(v) for v in c.max(axis=0) + 1)
    vol = np.zeros(shape, dtype=bool)
    vol[c[:, 0], c[:, 1], c[:, 2]] = True
    lab, n = ndimage.label(vol, structure=np.ones((3, 3, 3), dtype=bool))
    if n > 1 and shape[2] == n_theta:  # join across θ = ±π
        a = lab[:, :, 0]
        b = lab[:, :, -1]
        both = (a > 0) & (b > 0)
        if both.any():
            parent = np.arange(n + 1)

            def find(x):
                while parent[x] != x:
                    parent[x] = parent[parent[x]]
                    x = parent[x]
                return x

            for u, v in set(zip(a[both].tolist(), b[both].tolist())):
                ru, rv = find(u), find(v)
                if ru != rv:
                    parent[max(ru, rv)] = min(ru, rv)
            roots = np.array([find(x) for x in range(n + 1)])
            lab = roots[lab]
    return lab[c[:, 0], c[:, 1], c[:, 2]]


def heaviest_cluster(poses: np.ndarray, weights: np.ndarray, bin_xy_m: float = 0.5,
                     bin_theta_rad: float = math.radians(10.0)) -> ClusterEstimate:
    """Cluster poses (N, 3) with weights (N,) >= 0 and return the heaviest cluster's estimate."""
    n_theta = max(1, int(math.ceil(2.0 * math.pi / bin_theta_rad)))
    ix = np.floor(poses[:, 0] / bin_xy_m).astype(np.int64)
    iy = np.floor(poses[:, 1] / bin_xy_m).astype(np.int64)
    it = np.clip(np.floor((poses[:, 2] + math.pi) / bin_theta_rad).astype(np.int64), 0, n_theta - 1)
    ox, oy = int(ix.min()), int(iy.min())
    ny = int(iy.max()) - oy + 1
    keys = ((ix - ox) * ny + (iy - oy)) * n_theta + it  # one int64 per bin: faster than unique(axis=0)
    ukeys, inv = np.unique(keys, return_inverse=True)
    inv = inv.reshape(-1)
    uniq = np.column_stack([ukeys // (ny * n_theta) + ox, (ukeys // n_theta) % ny + oy, ukeys % n_theta])
    bin_label = _label_bins(uniq, n_theta)
    lab = bin_label[inv]
    _, lab = np.unique(lab, return_inverse=True)
    lab = lab.reshape(-1)
    w = np.asarray(weights, dtype=np.float64)
    tot = np.bincount(lab, weights=w)
    best = int(np.argmax(tot))
    members = lab == best
    mean, cov = weighted_mean_cov(poses[members], w[members])
    s = float(w.sum())
    frac = float(tot[best] / s) if s > 0 else float(members.mean())
    return ClusterEstimate(mean, cov, frac, members, int(tot.shape[0]))
