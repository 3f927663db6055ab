"""The network output as a measurement: its covariance from u_p / u_q and its heavy-tailed likelihood.

Heading variance from u_q: the network outputs q = (cos θ, sin θ); a small heading error δθ moves q by
|δθ| along the unit circle, so the heading variance is taken as ``Prediction.heading_var_rad2`` (= u_q,
see :mod:`hybridloc.net.predictor`). u_p is the total position variance (x and y summed), so each axis
gets u_p / 2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import partial

import numba as nb
import numpy as np

from hybridloc.geometry import angle_diff

__all__ = ["NetworkOutput", "prediction_covariance", "gauss_logpdf", "heavy_tailed_loglik", "network_loglik",
           "is_finite_prediction", "mixture_logpdf", "mixture_logpdf_reference", "logaddexp"]

#: Smallest standard deviation (m, rad) of a prediction covariance: keeps it invertible.
MIN_STD = 1e-3


@dataclass(frozen=True)
class NetworkOutput:
    """One network output and the gate's verdict on it.

    Attributes:
        prediction: a :class:`hybridloc.net.Prediction` (or any object with ``pose`` (3,), ``u_p`` (m²),
            ``u_q`` and ``heading_var_rad2`` (rad²); a mixture network's also has ``modes``, each with those
            fields and a ``weight``).
        accepted: whether the gate accepted it (at least one mode).
        modes: the accepted modes' indices into ``prediction.modes`` (the gate's
            :meth:`~hybridloc.net.gate.Gate.accepted_modes`), or None: the top mode alone (a one-mode network).
    """

    prediction: object
    accepted: bool
    modes: tuple[int, ...] | None = None

    @property
    def pose(self) -> np.ndarray:
        """(3,) the network's pose* (m, m, rad): the top mode's."""
        return np.asarray(self.prediction.pose, dtype=np.float64)

    def components(self) -> list[tuple[object, float]]:
        """The (mode, weight) pairs the localizer uses, weights renormalized to sum 1: the accepted modes of a
        mixture network (all its modes when it has no accepted one, for a proposal), else the top mode alone.
        A mode has ``pose``, ``u_p`` and ``heading_var_rad2`` like a Prediction."""
        all_modes = getattr(self.prediction, "modes", ())
        if len(all_modes) <= 1:
            return [(self.prediction, 1.0)]
        idx = list(self.modes) if self.modes else list(range(len(all_modes)))
        w = np.array([all_modes[k].weight for k in idx], dtype=np.float64)
        w = w / w.sum() if w.sum() > 0 else np.full(len(idx), 1.0 / len(idx))
        return [(all_modes[k], float(wk)) for k, wk in zip(idx, w)]


def _finite(m) -> bool:
    return bool(np.all(np.isfinite(m.pose)) and math.isfinite(m.u_p) and math.isfinite(m.u_q)
                and math.isfinite(m.heading_var_rad2))


def is_finite_prediction(pred) -> bool:
    """True when the pose, u_p, u_q and the heading variance of ``pred`` are all finite, and, for a mixture
    network, every mode's too and its weights (NaN weights make the whole output unusable)."""
    modes = getattr(pred, "modes", ())
    if len(modes) > 1 and not all(_finite(m) and math.isfinite(m.weight) and m.weight >= 0 for m in modes):
        return False
    return _finite(pred)


def prediction_covariance(pred, inflation: float = 1.0, pos_floor_m: float = 0.0,
                          yaw_floor_rad: float = 0.0) -> np.ndarray:
    """3×3 covariance (m², m², rad²) of a network prediction.

    Each position axis gets variance u_p / 2, the heading ``heading_var_rad2``; ``inflation`` multiplies
    the standard deviations; the floors (and :data:`MIN_STD`) bound them from below, π from above.
    """
    sp = max(math.sqrt(max(float(pred.u_p), 0.0) / 2.0) * inflation, pos_floor_m, MIN_STD)
    st = max(math.sqrt(max(float(pred.heading_var_rad2), 0.0)) * inflation, yaw_floor_rad, MIN_STD)
    st = min(st, math.pi)
    return np.diag([sp**2, sp**2, st**2])


def gauss_logpdf(poses: np.ndarray, mean: np.ndarray, cov: np.ndarray) -> np.ndarray:
    """log N(poses; mean, cov) for poses (N, 3), mean (3,), cov (3, 3), heading difference wrapped: (N,)."""
    d = poses - mean
    d[:, 2] = angle_diff(poses[:, 2], mean[2])
    inv = np.linalg.inv(cov)
    m = np.einsum("ni,ij,nj->n", d, inv, d)
    _, logdet = np.linalg.slogdet(cov)
    return -0.5 * (m + logdet + 3.0 * math.log(2.0 * math.pi))


def _kernel_args(comps):
    """The kernel's (means (K, 3), precisions (K, 3, 3), log constants (K,)) of the modes with weight > 0."""
    live = [(m, c, w) for m, c, w in comps if w > 0]
    means = np.array([m for m, _, _ in live], dtype=np.float64).reshape(-1, 3)
    covs = np.array([c for _, c, _ in live], dtype=np.float64).reshape(-1, 3, 3)
    logc = np.log([w for _, _, w in live]) - 0.5 * (np.linalg.slogdet(covs)[1] + 3.0 * math.log(2.0 * math.pi))
    return means, np.linalg.inv(covs), np.asarray(logc, dtype=np.float64).reshape(-1)


def mixture_logpdf(poses: np.ndarray, comps) -> np.ndarray:
    """log Σ_k w_k N(poses; mean_k, cov_k) for poses (N, 3) and components [(mean (3,), cov (3, 3), w_k)]: (N,).
    Summed by :func:`_mixture_kernel` in one pass over the particles (held to :func:`mixture_logpdf_reference`
    at rtol 1e-12, one component to :func:`gauss_logpdf`; 20k particles: 0.2 ms against 3.2 ms for that
    einsum, a scratch timing loop)."""
    means, prec, logc = _kernel_args(comps)
    return _mixture_kernel(np.ascontiguousarray(poses, dtype=np.float64).reshape(-1, 3), means, prec, logc,
                           0.0, -math.inf)


def mixture_logpdf_reference(poses: np.ndarray, comps) -> np.ndarray:
    """Plain NumPy twin of :func:`mixture_logpdf`: one :func:`gauss_logpdf` per component, then log-sum-exp."""
    x = np.asarray(poses, dtype=np.float64)
    terms = np.stack([math.log(w) + gauss_logpdf(x, np.asarray(m, dtype=np.float64), c) for m, c, w in comps if w > 0])
    return np.logaddexp.reduce(terms, axis=0)


@nb.njit(cache=True, inline="always")
def logaddexp(a: float, b: float) -> float:
    """``np.logaddexp(a, b)`` for two floats inside numba kernels (the same branches: ties, ±inf, NaN)."""
    if a == b:
        return a + math.log(2.0)
    if a > b:
        return a + math.log1p(math.exp(b - a))
    if a < b:
        return b + math.log1p(math.exp(a - b))
    return math.nan


@nb.njit(cache=True, boundscheck=False)
def _mixture_kernel(poses, means, prec, logc, log_keep, log_floor):
    """(N,) log(exp(log_keep) Σ_k exp(logc[k] − ½ dᵀ prec[k] d) + exp(log_floor)), d = pose − means[k] with the
    heading difference wrapped to (−π, π] as :func:`hybridloc.geometry.wrap_angle` does; poses (N, 3), means
    (K, 3), prec (K, 3, 3), logc (K,); log_floor −inf: no floor (and log_keep unused)."""
    n, k = poses.shape[0], means.shape[0]
    out = np.empty(n)
    terms = np.empty(k)
    two_pi = 2.0 * math.pi
    for i in range(n):
        top = -math.inf
        for j in range(k):
            d0 = poses[i, 0] - means[j, 0]
            d1 = poses[i, 1] - means[j, 1]
            d2 = poses[i, 2] - means[j, 2]
            if not -math.pi < d2 <= math.pi:  # the modulo only off the principal range (or NaN)
                d2 = (d2 + math.pi) % two_pi - math.pi
                if d2 <= -math.pi:
                    d2 += two_pi
            p = prec[j]
            q = (d0 * (p[0, 0] * d0 + p[0, 1] * d1 + p[0, 2] * d2) + d1 * (p[1, 0] * d0 + p[1, 1] * d1 + p[1, 2] * d2)
                 + d2 * (p[2, 0] * d0 + p[2, 1] * d1 + p[2, 2] * d2))
            terms[j] = logc[j] - 0.5 * q
            top = max(top, terms[j])
        if k == 1:
            v = terms[0]
        elif top == -math.inf:
            v = -math.inf
        else:
            acc = 0.0
            for j in range(k):
                acc += math.exp(terms[j] - top)
            v = top + math.log(acc)
        out[i] = logaddexp(log_keep + v, log_floor) if log_floor > -math.inf else v
    return out


def heavy_tailed_loglik(poses: np.ndarray, mean, cov: np.ndarray, eps: float, log_uniform: float,
                        comps=None) -> np.ndarray:
    """log((1 - ε) N(x; mean, cov) + ε U(x)) for poses (N, 3): (N,); with ``comps`` [(mean, cov, weight)] the
    Gaussian is their mixture Σ_k w_k N(x; mean_k, cov_k) (``mean`` and ``cov`` then unused).

    U is the uniform density over the map's free space and headings, ``log_uniform`` its log
    (1 / (free area · 2π)); far from the network pose the penalty is bounded by ε U.
    """
    means, prec, logc = _kernel_args([(mean, cov, 1.0)] if comps is None else comps)
    keep, floor = (0.0, -math.inf) if eps <= 0 else (math.log1p(-eps), math.log(eps) + log_uniform)
    return _mixture_kernel(np.ascontiguousarray(poses, dtype=np.float64).reshape(-1, 3), means, prec, logc, keep,
                           floor)


def network_loglik(comps, eps: float, log_uniform: float):
    """The network measurement of one frame's accepted components [(pose (3,), cov (3, 3), weight)]: a function
    poses (N, 3) -> (N,) log-likelihoods (:func:`heavy_tailed_loglik`, their mixture when there are several)."""
    return partial(heavy_tailed_loglik, mean=comps[0][0], cov=comps[0][1], eps=eps, log_uniform=log_uniform,
                   comps=comps if len(comps) > 1 else None)
