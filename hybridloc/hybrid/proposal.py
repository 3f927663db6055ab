"""The mixture proposal: particles drawn from the network's distribution, with the proposal divided out.

A fraction φ of the particles is drawn from the network's Gaussian q instead of the motion model. All
particles then carry the importance correction of the deterministic mixture
``log π(x) - log((1 - φ) π(x) + φ q(x))`` (Mixture-MCL, Thrun et al. 2001; als_ros does not divide it
out), where π is the predicted prior: a Gaussian kernel density of the predicted particles plus a small
kidnap floor ε_k times a uniform density over free space (the robot may have been moved).

The KDE on SE(2) is a numba kernel (:func:`log_kde_se2`) beside its NumPy reference
(:func:`log_kde_se2_reference`). Serial below :data:`PARALLEL_MIN_PAIRS` pose-kernel pairs (at 2k x 64
an OpenMP region costs more than the work); above it the serial or the parallel build (over poses) is
chosen per size by timing both (:data:`KDE_THREADS`, :mod:`hybridloc.threadchoice`). Each pose's value is
computed by one compiled row function either way, so both give bit-identical results. The row's exp is
written out (range reduction, a polynomial, the exponent bits) so that the compiler vectorizes it, where a
libm call per pair is not: at 20k poses x 64 kernels the serial kernel takes 3.9 ms against 10.3 ms with
``math.exp`` (a scratch timing loop), within 1e-13 relative of the reference.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hybridloc.geometry import angle_diff, wrap_angle
from hybridloc.hybrid.measurement import logaddexp, mixture_logpdf
from hybridloc.hybrid.params import InjectionParams
from hybridloc.mcl.lost import mahalanobis
from hybridloc.threadchoice import ThreadChoice
from hybridloc.vecmath import exp_join, exp_split

__all__ = ["log_kde_se2", "log_kde_se2_reference", "MixtureProposal", "injection_fraction", "PARALLEL_MIN_PAIRS",
           "KDE_THREADS", "NEAR_NATS"]

PARALLEL_MIN_PAIRS = 400_000
#: the serial / parallel choice of :func:`log_kde_se2`, measured from PARALLEL_MIN_PAIRS pairs on (serial below)
KDE_THREADS = ThreadChoice("mixture-proposal KDE", floor=PARALLEL_MIN_PAIRS)

#: The correction is evaluated exactly only where log q is within this many nats of its maximum (and at
#: the injected particles); beyond, φ q < 1e-2 of the kidnap floor of π and the correction is the constant
#: log(1 / (1 - φ)).
NEAR_NATS = 12.0


# exp(t) for t <= 0 without a libm call (hybridloc.vecmath), so the compiler can vectorize it. Terms more than
# 708 below the row's maximum (under 1e-307 of it) count as exp(-708).
#: the row kernel's flags: finite inputs (the wrapper sees to it), fused multiply-adds, no reassociation
_ROW_FLAGS = {"nnan", "ninf", "nsz", "contract"}


@nb.njit(cache=True, fastmath=_ROW_FLAGS)
def _row(xi0, xi1, xi2, rx, ry, ra, lw, inv_h, terms, a, p):
    """log Σ_j exp(terms_j) for one pose, terms_j = lw_j - |(x - ref_j) / h|² / 2 with the θ difference wrapped
    into [-π, π) by one add or subtract (both angles lie in [-π, π]). All inputs finite; ``terms``, ``a``, ``p``
    (K,) scratch. One compiled function for the serial and the parallel kernel, so both give the same bits."""
    k = rx.shape[0]
    two_pi = 2.0 * math.pi
    for j in range(k):
        dx = (xi0 - rx[j]) * inv_h[0]
        dy = (xi1 - ry[j]) * inv_h[1]
        da = xi2 - ra[j]
        da = (da - two_pi * (da >= math.pi) + two_pi * (da < -math.pi)) * inv_h[2]
        terms[j] = lw[j] - 0.5 * (dx * dx + dy * dy + da * da)
    m = -1e308
    for j in range(k):
        m = max(m, terms[j])
    for j in range(k):
        a[j], p[j] = exp_split(max(terms[j] - m, -708.0))
    exp_join(a, p, k)
    s0 = s1 = s2 = s3 = 0.0  # four partial sums in a fixed order: the same bits on every build
    j = 0
    while j + 4 <= k:
        s0 += a[j]
        s1 += a[j + 1]
        s2 += a[j + 2]
        s3 += a[j + 3]
        j += 4
    while j < k:
        s0 += a[j]
        j += 1
    return m + math.log((s0 + s1) + (s2 + s3))


@nb.njit(cache=True)
def _log_kde_serial(x, rx, ry, ra, lw, h):
    n, k = x.shape[0], rx.shape[0]
    out = np.empty(n)
    norm = -(math.log(h[0]) + math.log(h[1]) + math.log(h[2])) - 1.5 * math.log(2.0 * math.pi)
    terms, a, p = np.empty(k), np.empty(k), np.empty(k)
    inv_h = 1.0 / h
    for i in range(n):
        out[i] = _row(x[i, 0], x[i, 1], x[i, 2], rx, ry, ra, lw, inv_h, terms, a, p) + norm
    return out


@nb.njit(cache=True, parallel=True)
def _log_kde_parallel(x, rx, ry, ra, lw, h):
    n, k = x.shape[0], rx.shape[0]
    out = np.empty(n)
    norm = -(math.log(h[0]) + math.log(h[1]) + math.log(h[2])) - 1.5 * math.log(2.0 * math.pi)
    inv_h = 1.0 / h
    chunk = 256  # rows per work item: one set of scratch rows per item, not one heap allocation per pose
    for c in nb.prange((n + chunk - 1) // chunk):
        terms, a, p = np.empty(k), np.empty(k), np.empty(k)
        for i in range(c * chunk, min(n, (c + 1) * chunk)):
            out[i] = _row(x[i, 0], x[i, 1], x[i, 2], rx, ry, ra, lw, inv_h, terms, a, p) + norm
    return out


def log_kde_se2(x, ref, ref_logw, h, parallel: bool | None = None) -> np.ndarray:
    """log Σ_k w_k N(x_i; ref_k, diag(h²)) for x (N, 3), ref (K, 3), normalized log-weights (K,), h (3,).

    Headings in [-π, π]. Returns (N,) float64: NaN where a pose is not finite, -inf everywhere when no kernel
    has a finite log-weight; within 1e-13 relative of :func:`log_kde_se2_reference`. ``parallel`` None: the
    serial kernel below PARALLEL_MIN_PAIRS pairs (N * K), above it the build :data:`KDE_THREADS` measured faster
    (same result).
    """
    x = np.ascontiguousarray(x, dtype=np.float64).reshape(-1, 3)
    lw = np.asarray(ref_logw, dtype=np.float64)
    live = np.isfinite(lw) & np.isfinite(ref).all(axis=1)  # a kernel of weight 0 (or nowhere) adds nothing
    if not live.all():
        ref, lw = ref[live], lw[live]
    if ref.shape[0] == 0:
        return np.full(x.shape[0], -np.inf)
    bad = ~np.isfinite(x).all(axis=1)
    if bad.any():
        out = np.full(x.shape[0], np.nan)
        out[~bad] = log_kde_se2(x[~bad], ref, lw, h, parallel)
        return out
    rx, ry, ra = (np.ascontiguousarray(ref[:, c], dtype=np.float64) for c in range(3))
    args = (x, rx, ry, ra, np.ascontiguousarray(lw), np.asarray(h, dtype=np.float64))
    if parallel is None:
        return KDE_THREADS.run(x.shape[0] * rx.shape[0], _log_kde_serial, _log_kde_parallel, *args)
    return (_log_kde_parallel if parallel else _log_kde_serial)(*args)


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
            and all(mahalanobis(m, c, last_est.cluster_pose, last_est.cov) <= disagree_mahalanobis
                    and math.dist(m[:2], last_est.cluster_pose[:2]) <= params.agree_dist_m for m, c, _ in comps)):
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

    def _log_kde(self, x, ref, ref_logw) -> np.ndarray:
        """log of the weighted KDE of ``ref`` (K, 3) at poses x (M, 3) (π without its kidnap floor)."""
        p = self.params
        h = np.array([p.kde_bandwidth_m, p.kde_bandwidth_m, p.kde_bandwidth_rad])
        top = float(np.max(ref_logw))
        w = ref_logw - (top + math.log(np.exp(ref_logw - top).sum()))
        return log_kde_se2(x, ref, w, h)

    def _floor(self) -> tuple[float, float]:
        """π = exp(keep) KDE + exp(floor): (log(1 - ε_k), log(ε_k U))."""
        return math.log1p(-self.params.kidnap_prior), math.log(self.params.kidnap_prior) + self.log_uniform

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
        lq = mixture_logpdf(all_poses, comps)
        near = lq > lq.max() - NEAR_NATS
        near[replace_idx] = True
        fresh = np.zeros(n, dtype=np.bool_)
        fresh[replace_idx] = True
        kde = np.full(n, np.nan)
        kde[near] = self._log_kde(all_poses[near], ref, ref_w)
        new_logw = _corrected(logw, lq, kde, near, fresh, self.grid.is_free(all_poses[:, :2]), phi, -math.log(n),
                              *self._floor())
        mcl.propose(all_poses, new_logw)


@nb.njit(cache=True)
def _corrected(logw, lq, kde, near, fresh, inside, phi, fresh_logw, keep, floor):
    """(N,) the log-weights after the proposal: ``logw`` (``fresh_logw`` at the fresh particles) plus the correction
    log π - log((1 - φ) π + φ q), π from ``kde`` with the kidnap floor where ``near``, elsewhere the constant
    -log(1 - φ); -inf off free space (zero prior)."""
    l1 = math.log1p(-phi)
    odds = math.log(phi) - l1
    out = np.empty(logw.shape[0])
    for i in range(logw.shape[0]):
        if not inside[i]:
            out[i] = -math.inf
            continue
        base = fresh_logw if fresh[i] else logw[i]
        if near[i]:
            # log π - log((1 - φ) π + φ q) = -log(1 - φ) - log(1 + e^d), d = log(φ q / ((1 - φ) π))
            d = lq[i] - logaddexp(keep + kde[i], floor) + odds
            out[i] = base - l1 - logaddexp(0.0, d)
        else:
            out[i] = base - l1
    return out
