"""KLD-sampling (Fox 2003): how many particles approximate the posterior to within ε (KL) w.p. 1-δ.

    n(k) = (k - 1) / (2ε) · (1 - 2 / (9(k - 1)) + sqrt(2 / (9(k - 1))) · z_{1-δ})³

where k is the number of histogram bins (x, y, θ) holding at least one particle. The vectorized
form used here: resample ``max_particles`` candidates, shuffle them, count the distinct bins of
every prefix, and keep the shortest prefix whose length reaches n(k) (clipped to [min, max]).
This is the sequential algorithm of Fox's table 1 with the draws made up front.
"""

from __future__ import annotations

import math
from statistics import NormalDist

import numpy as np

from hybridloc.mcl.params import KLDParams

__all__ = ["kld_bound", "bin_keys", "kld_prefix_size"]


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
