"""The mixture proposal: particles drawn from the network's distribution, with the proposal divided out.

A fraction φ of the particles is drawn from the network's Gaussian q instead of the motion model. All
particles then carry the importance correction of the deterministic mixture
``log π(x) - log((1 - φ) π(x) + φ q(x))`` (Mixture-MCL, Thrun et al. 2001; als_ros does not divide it
out), where π is the predicted prior: a Gaussian kernel density of the predicted particles plus a small
kidnap floor ε_k times a uniform density over free space (the robot may have been moved).

The KDE on SE(2) is a numba kernel (:func:`log_kde_se2`) beside its NumPy reference
(:func:`log_kde_se2_reference`). Serial below :data:`PARALLEL_MIN_PAIRS` pose-kernel pairs (at 2k x 64
an OpenMP region costs more than the work); above it the serial or the parallel build (over poses) is
chosen per size by timing both (:data:`KDE_THREADS`, :mod:`hybridloc.threadchoice`; at 20k particles x 64
kernels the parallel one took the injection step from 26 to 19 ms on 2 cores in ``hybridloc bench
hybrid``). Each pose's value is computed by the same operations in the same order either way, so both
give bit-identical results. Per pair the kernel multiplies by 1 / h and wraps the heading difference by one
add or subtract (both angles are in [-π, π]); with a modulo and three divisions per pair the serial kernel
took 23-37 ms at 20k x 64 (two runs), now 9.7-9.8 ms. The exp per pair is what is left, and the parallel
build gains little over it (8.3 ms; a bare exp-sum loop scales as little on this 2-core VM, where the scan's
gathers gain 1.9x).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hybridloc.geometry import angle_diff, wrap_angle
from hybridloc.hybrid.measurement import mixture_logpdf
from hybridloc.hybrid.params import InjectionParams
from hybridloc.mcl.lost import mahalanobis
from hybridloc.threadchoice import ThreadChoice

__all__ = ["log_kde_se2", "log_kde_se2_reference", "MixtureProposal", "injection_fraction", "PARALLEL_MIN_PAIRS",
           "KDE_THREADS", "NEAR_NATS"]

PARALLEL_MIN_PAIRS = 400_000
#: the serial / parallel choice of :func:`log_kde_se2`, measured from PARALLEL_MIN_PAIRS pairs on (serial below)
KDE_THREADS = ThreadChoice("mixture-proposal KDE", floor=PARALLEL_MIN_PAIRS)

#: The correction is evaluated exactly only where log q is within this many nats of its maximum (and at
#: the injected particles); beyond, φ q < 1e-2 of the kidnap floor of π and the correction is the constant
#: log(1 / (1 - φ)).
NEAR_NATS = 12.0


@nb.njit(cache=True, inline="always")
def _row(x, i, ref, ref_logw, inv_h, norm, terms):
    """log Σ_j exp(terms_j) + norm for pose i, terms_j = log w_j - |(x_i - ref_j) / h|² / 2 (θ difference wrapped
    into [-π, π) by one add or subtract: both angles lie in [-π, π], so the difference is within (-2π, 2π))."""
    k = ref.shape[0]
    two_pi = 2.0 * math.pi
    m = -np.inf
    xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
    for j in range(k):
        dx = (xi0 - ref[j, 0]) * inv_h[0]
        dy = (xi1 - ref[j, 1]) * inv_h[1]
        da = xi2 - ref[j, 2]
        if da >= math.pi:
            da -= two_pi
        elif da < -math.pi:
            da += two_pi
        da *= inv_h[2]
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
    inv_h = 1.0 / h
    for i in range(n):
        out[i] = _row(x, i, ref, ref_logw, inv_h, norm, terms)
    return out


@nb.njit(cache=True, parallel=True)
def _log_kde_parallel(x, ref, ref_logw, h):
    n = x.shape[0]
    out = np.empty(n)
    norm = -(math.log(h[0]) + math.log(h[1]) + math.log(h[2])) - 1.5 * math.log(2.0 * math.pi)
    inv_h = 1.0 / h
    chunk = 256  # rows per work item: one scratch row per item, not one heap allocation per pose
    for c in nb.prange((n + chunk - 1) // chunk):
        terms = np.empty(ref.shape[0])
        for i in range(c * chunk, min(n, (c + 1) * chunk)):
            out[i] = _row(x, i, ref, ref_logw, inv_h, norm, terms)
    return out


def log_kde_se2(x, ref, ref_logw, h, parallel: bool | None = None) -> np.ndarray:
    """log Σ_k w_k N(x_i; ref_k, diag(h²)) for x (N, 3), ref (K, 3), normalized log-weights (K,), h (3,).

    Returns (N,) float64; -inf where every kernel underflows. ``parallel`` None: the serial kernel below
    PARALLEL_MIN_PAIRS pairs (N * K), above it the build :data:`KDE_THREADS` measured faster (same result).
    """
    if parallel is None:
        return KDE_THREADS.run(x.shape[0] * ref.shape[0], _log_kde_serial, _log_kde_parallel, x, ref, ref_logw, h)
    return (_log_kde_parallel if parallel else _log_kde_serial)(x, ref, ref_logw, h)


def log_kde_se2_reference(x, ref, ref_logw, h) -> np.ndarray:
    """Plain NumPy twin of :func:`log_kde_se2` (N x K memory; for tests)."""
    d = (x[:, None, :] - ref[None]) / h
    d[..., 2] = angle_diff(x[:, None, 2], ref[None, :, 2]) / h[2]
    terms = ref_logw[None] - 0.5 * (d**2).sum(-1)
    return np.logaddexp.reduce(terms, axis=1) - np.log(h).sum() - 1.5 * math.log(2.0 * math.pi)


def injection_fraction(params: InjectionParams, accepted: bool, tracking: bool, comps, last_est,
                       disagree_mahalanobis: float) -> float:
    """φ for this network output with components [(pose (3,), cov (3, 3), weight)]: ``fraction`` if the gate
    accepted it, else ``rejected_fraction``; 0 while tracking when every component agrees with the last
    estimate (Mahalanobis within ``disagree_mahalanobis`` and within ``agree_dist_m``): its particles are
    already in the cloud."""
    phi = params.fraction if accepted else params.rejected_fraction
    if (phi > 0 and not params.when_agreeing and tracking and last_est is not None
            and all(mahalanobis(m, c, last_est.pose, last_est.cov) <= disagree_mahalanobis
                    and math.dist(m[:2], last_est.pose[:2]) <= params.agree_dist_m for m, c, _ in comps)):
        return 0.0
    return phi


class MixtureProposal:
    """Replaces φ N particles of an MCL with draws from the network's distribution q (one Gaussian, or a
    mixture Σ_k w_k N(mean_k, cov_k) over a mixture network's modes) and corrects all weights.

    Args:
        params: :class:`~hybridloc.hybrid.params.InjectionParams`.
        grid: the map (a pose inside a wall has zero prior).
        log_uniform: log of the uniform density over free space and headings (1 / (area · 2π)).
        rng: the localizer's generator.
    """

    def __init__(self, params: InjectionParams, grid, log_uniform: float, rng: np.random.Generator):
        self.params = params
        self.grid = grid
        self.log_uniform = log_uniform
        self.rng = rng

    def log_prior(self, x: np.ndarray, ref: np.ndarray, ref_logw: np.ndarray) -> np.ndarray:
        """log π(x) for poses (M, 3): the weighted KDE of ``ref`` (K, 3) with the kidnap floor."""
        p = self.params
        h = np.array([p.kde_bandwidth_m, p.kde_bandwidth_m, p.kde_bandwidth_rad])
        w = ref_logw - np.logaddexp.reduce(ref_logw)
        kde = log_kde_se2(np.ascontiguousarray(x), np.ascontiguousarray(ref), np.ascontiguousarray(w), h)
        return np.logaddexp(math.log1p(-p.kidnap_prior) + kde, math.log(p.kidnap_prior) + self.log_uniform)

    def draw(self, comps, m: int) -> np.ndarray:
        """m poses (m, 3) from the components [(mean (3,), cov (3, 3), weight)] (counts ~ multinomial)."""
        # the covariances are PSD by construction (prediction_covariance: a floored diagonal), so NumPy's check
        # (an allclose of its SVD, 60 % of the call) is skipped; the draws are the same bit for bit
        if len(comps) == 1:
            new = self.rng.multivariate_normal(comps[0][0], comps[0][1], size=m, check_valid="ignore")
        else:
            counts = self.rng.multinomial(m, np.array([w for _, _, w in comps]))
            new = np.vstack([self.rng.multivariate_normal(mu, c, size=k, check_valid="ignore")
                             for (mu, c, _), k in zip(comps, counts) if k > 0])
        new[:, 2] = wrap_angle(new[:, 2])
        return new

    def apply(self, mcl, comps, phi: float) -> None:
        """Propose into ``mcl`` (a :class:`~hybridloc.mcl.MonteCarloLocalizer`) from the components
        [(mean (3,), cov (3, 3), weight)] of q."""
        n = mcl.n
        m = max(1, int(round(phi * n)))
        poses, logw = mcl.poses, mcl.log_weights
        k = min(n, self.params.kde_subsample)
        idx = self.rng.choice(n, size=k, replace=False) if n > k else np.arange(n)
        ref, ref_w = poses[idx].copy(), logw[idx].copy()  # π from a subsample of the predicted particles
        new = self.draw(comps, m)
        replace_idx = self.rng.choice(n, size=m, replace=False)
        all_poses = poses.copy()
        all_poses[replace_idx] = new
        inside = self.grid.is_free(all_poses[:, :2])
        lq = mixture_logpdf(all_poses, comps)
        near = lq > lq.max() - NEAR_NATS
        near[replace_idx] = True
        corr = np.full(n, -math.log1p(-phi))
        lpi = self.log_prior(all_poses[near], ref, ref_w)
        corr[near] = lpi - np.logaddexp(math.log1p(-phi) + lpi, math.log(phi) + lq[near])
        new_logw = logw.copy()
        new_logw[replace_idx] = np.logaddexp.reduce(logw) - math.log(n)  # fresh particles start at the mean weight
        new_logw = new_logw + corr
        new_logw[~inside] = -np.inf  # a pose inside a wall has zero prior
        mcl.propose(all_poses, new_logw)
