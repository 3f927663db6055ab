"""The network output as a measurement: its covariance from u_p / u_q and its heavy-tailed likelihood.

Heading variance from u_q: the network outputs q = (cos θ, sin θ); a small heading error δθ moves q by
|δθ| along the unit circle, so the heading variance is taken as ``Prediction.heading_var_rad2`` (= u_q,
see :mod:`hybridloc.net.predictor`). u_p is the total position variance (x and y summed), so each axis
gets u_p / 2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hybridloc.geometry import angle_diff

__all__ = ["NetworkOutput", "prediction_covariance", "gauss_logpdf", "heavy_tailed_loglik", "is_finite_prediction"]

#: Smallest standard deviation (m, rad) of a prediction covariance: keeps it invertible.
MIN_STD = 1e-3


@dataclass(frozen=True)
class NetworkOutput:
    """One network output and the gate's verdict on it.

    Attributes:
        prediction: a :class:`hybridloc.net.Prediction` (or any object with ``pose`` (3,), ``u_p`` (m²),
            ``u_q`` and ``heading_var_rad2`` (rad²)).
        accepted: whether the gate accepted it.
    """

    prediction: object
    accepted: bool

    @property
    def pose(self) -> np.ndarray:
        """(3,) the network's pose* (m, m, rad)."""
        return np.asarray(self.prediction.pose, dtype=np.float64)


def is_finite_prediction(pred) -> bool:
    """True when the pose, u_p, u_q and the heading variance of ``pred`` are all finite."""
    return bool(np.all(np.isfinite(pred.pose)) and math.isfinite(pred.u_p) and math.isfinite(pred.u_q)
                and math.isfinite(pred.heading_var_rad2))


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


def heavy_tailed_loglik(poses: np.ndarray, mean, cov: np.ndarray, eps: float, log_uniform: float) -> np.ndarray:
    """log((1 - ε) N(x; mean, cov) + ε U(x)) for poses (N, 3): (N,).

    U is the uniform density over the map's free space and headings, ``log_uniform`` its log
    (1 / (free area · 2π)); far from the network pose the penalty is bounded by ε U.
    """
    lg = gauss_logpdf(poses, np.asarray(mean, dtype=np.float64), cov)
    if eps <= 0:
        return lg
    return np.logaddexp(math.log1p(-eps) + lg, math.log(eps) + log_uniform)
