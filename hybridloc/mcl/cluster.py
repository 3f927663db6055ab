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

import numba as nb
import numpy as np

from hybridloc.geometry import angle_diff, circular_mean
from hybridloc.mcl.binning import bin_bounds, bin_cells, dense_index, heaviest_label, member_stats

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
    """Connected-component label (K,) of the occupied bins ``cells`` (K, 3) = (ix, iy, it): a dense volume when it
    pays (:func:`_dense_pays`), else the union-find over the occupied bins alone (the same partition)."""
    lo = cells.min(axis=0)
    shape = tuple(int(v) for v in cells.max(axis=0) - lo + 1)
    if not _dense_pays(math.prod(shape), cells.shape[0]):  # a sparse set spread far apart: the union-find
        return _label_bins_sparse(cells, n_theta)
    return _label_bins_dense(cells, n_theta)


def _label_bins_dense(cells: np.ndarray, n_theta: int) -> np.ndarray:
    """:func:`_label_bins` by scipy.ndimage.label over the bounding box of the bins (26-neighbourhood; across
    θ = ±π only the same (x, y) bin joins)."""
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


def _label_bins_sparse(cells: np.ndarray, n_theta: int) -> np.ndarray:
    """Same labels as :func:`_label_bins_dense` (up to numbering) from a union-find over the K occupied bins
    (:func:`_union_find_bins`): O(K) once the bins are in key order, whatever the extent (970k bins of 1M
    particles spread over a 450 m building: 0.17 s, where a neighbour graph with 27 binary searches took 1.54 s)."""
    c = cells - cells.min(axis=0)
    ny = int(c[:, 1].max()) + 3
    t = np.ascontiguousarray(cells[:, 2], dtype=np.int64)
    keys = ((c[:, 0] + 1) * ny + (c[:, 1] + 1)) * n_theta + t
    if keys.shape[0] > 1 and not np.all(keys[1:] > keys[:-1]):  # the callers pass bins in key order already
        order = np.argsort(keys, kind="stable")
        lab = np.empty(keys.shape[0], dtype=np.int64)
        lab[order] = _union_find_bins(np.ascontiguousarray(keys[order]), np.ascontiguousarray(t[order]), n_theta,
                                      ny)
        return lab + 1
    return _union_find_bins(np.ascontiguousarray(keys), t, n_theta, ny) + 1


@nb.njit(cache=True, boundscheck=False)
def _find(parent, i):
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


@nb.njit(cache=True, boundscheck=False)
def _merge_join(keys, t, parent, delta, dt, n_theta, wrap):
    """Union every bin i with the bin of key keys[i] + delta, if there is one: one merge pass (the targets rise
    with i). Only bins whose θ bin plus dt stays in [0, n_theta) take part (else the key would step into the
    next (x, y) bin), or with ``wrap`` only the top θ bins."""
    k = keys.shape[0]
    j = 0
    for i in range(k):
        if (t[i] != n_theta - 1) if wrap else (t[i] + dt < 0 or t[i] + dt >= n_theta):
            continue
        target = keys[i] + delta
        while j < k and keys[j] < target:
            j += 1
        if j < k and keys[j] == target:
            a, b = _find(parent, i), _find(parent, j)
            if a != b:
                parent[max(a, b)] = min(a, b)


@nb.njit(cache=True, boundscheck=False)
def _union_find_bins(keys, t, n_theta, ny):
    """Root index (K,) of each bin's component. ``keys`` (K,) strictly increasing, key = ((x + 1) ny + (y + 1))
    n_theta + t; ``t`` (K,) the θ bins. Each of the 13 forward neighbour offsets (dx, dy, dt) is a constant key
    step, so one merge pass per offset finds every neighbour pair (the targets rise with i); a neighbour across
    θ = ±π joins only the same (x, y) bin (as the dense labelling), in a 14th pass."""
    k = keys.shape[0]
    parent = np.arange(k)
    for dx in range(2):
        for dy in range(-1, 2):
            for dt in range(-1, 2):
                if dx == 0 and (dy < 0 or (dy == 0 and dt <= 0)):
                    continue  # the backward half: the same pairs seen from the other bin
                _merge_join(keys, t, parent, (dx * ny + dy) * n_theta + dt, dt, n_theta, False)
    _merge_join(keys, t, parent, -(n_theta - 1), 0, n_theta, True)  # θ = ±π: an (x, y)'s top θ bin, its bottom one
    out = np.empty(k, dtype=np.int64)
    for i in range(k):
        out[i] = _find(parent, i)
    return out


_DENSE_MAX_BINS = 8_000_000
#: the dense volume is used only while it holds at most this many bins per particle (or occupied bin): a few
#: particles spread over a building (augmented MCL's uniform injection) would otherwise cost a pass over every
#: bin of the map each step (10 ms at 500 particles on a 116 x 108 m map), whatever their number
_DENSE_BINS_PER_ITEM = 64


def _dense_pays(size: int, items: int) -> bool:
    """True when a dense bin volume of ``size`` bins is the cheaper way for ``items`` particles or bins."""
    return size <= _DENSE_MAX_BINS and size <= _DENSE_BINS_PER_ITEM * max(1, items)


def heaviest_cluster(poses: np.ndarray, weights: np.ndarray, bin_xy_m: float = 0.5,
                     bin_theta_rad: float = math.radians(10.0)) -> ClusterEstimate:
    """Cluster poses (N, 3) with weights (N,) >= 0 and return the heaviest cluster's estimate.

    The occupied bins are found with a dense bin count over their bounding box (no sort) when that box has at
    most 8 M bins (a 140 × 140 m map at 0.5 m × 10°) and at most 64 bins a particle, else with a sort; they
    are labelled the same way (a dense volume, or a neighbour graph of the occupied bins), so no step costs
    work in proportion to the map's size. Which path runs can only matter for clusters of exactly equal weight
    (then the first label wins, and the paths number the labels differently).
    """
    poses = np.ascontiguousarray(poses, dtype=np.float64)
    w = np.ascontiguousarray(weights, dtype=np.float64)
    n_theta = max(1, int(math.ceil(2.0 * math.pi / bin_theta_rad)))
    lo, hi = bin_bounds(poses, float(bin_xy_m), float(bin_theta_rad), n_theta)
    shape = hi - lo + 1
    size = int(shape[0]) * int(shape[1]) * int(shape[2])
    if _dense_pays(size, poses.shape[0]):
        inv, uniq, bin_w = dense_index(poses, w, float(bin_xy_m), float(bin_theta_rad), n_theta, lo, shape)
    else:
        cells = bin_cells(poses, float(bin_xy_m), float(bin_theta_rad), n_theta)[0]
        ox, oy = int(lo[0]), int(lo[1])
        ny = int(shape[1])
        keys = ((cells[:, 0] - ox) * ny + (cells[:, 1] - oy)) * n_theta + cells[:, 2]
        ukeys, inv = np.unique(keys, return_inverse=True)
        inv = inv.reshape(-1)
        uniq = np.column_stack([ukeys // (ny * n_theta) + ox, (ukeys // n_theta) % ny + oy, ukeys % n_theta])
        bin_w = np.bincount(inv, weights=w, minlength=ukeys.shape[0])
    # labels as they come (not renumbered: a sort of K bins), so ties still go to the lowest label
    bin_label = np.ascontiguousarray(_label_bins(uniq, n_theta), dtype=np.int64).reshape(-1)
    n_lab = int(bin_label.max()) + 1
    n_clusters = int(np.count_nonzero(np.bincount(bin_label, minlength=n_lab)))
    inv = np.ascontiguousarray(inv)
    best, tot_best = heaviest_label(bin_w, bin_label, n_lab)
    members = np.empty(poses.shape[0], dtype=np.bool_)
    mean, cov = member_stats(poses, w, bin_label, inv, best, members)
    s = float(w.sum())
    frac = float(tot_best / s) if s > 0 else float(members.mean())
    return ClusterEstimate(mean, cov, frac, members, n_clusters)
