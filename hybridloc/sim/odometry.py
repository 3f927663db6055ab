"""Wheel odometry of a differential-drive robot with drift (Probabilistic Robotics table 5.6).

The true motion between two ground-truth poses is decomposed into (δrot1, δtrans, δrot2) and
each part is perturbed by zero-mean Gaussian noise with variance (PR table 5.6, "sample(b²)")

    δrot1:  alpha1 · δrot1² + alpha2 · δtrans²
    δtrans: alpha3 · δtrans² + alpha4 · (δrot1² + δrot2²)
    δrot2:  alpha1 · δrot2² + alpha2 · δtrans²

The noisy increments are composed onto the previous odometry pose, so the odometry drifts like a
real robot's, and the MCL odometry motion model with the same alphas is exactly the generative
model. Below ``min_trans_m`` the motion counts as a rotation in place (δrot1 = 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hybridloc.errors import ConfigError
from hybridloc.geometry import angle_diff, wrap_angle

__all__ = ["OdometryParams", "decompose", "recompose", "simulate_odometry"]


@dataclass(frozen=True)
class OdometryParams:
    """Odometry drift (Probabilistic Robotics table 5.6).

    Attributes:
        alpha1_rad2_per_rad2: rotation noise from rotation (alpha1).
        alpha2_rad2_per_m2: rotation noise from translation (alpha2).
        alpha3_m2_per_m2: translation noise from translation (alpha3).
        alpha4_m2_per_rad2: translation noise from rotation (alpha4).
        min_trans_m: translations below this are rotations in place (δrot1 := 0).
    """

    alpha1_rad2_per_rad2: float = 0.02
    alpha2_rad2_per_m2: float = 0.002
    alpha3_m2_per_m2: float = 0.01
    alpha4_m2_per_rad2: float = 0.002
    min_trans_m: float = 0.001

    def __post_init__(self):
        for k in ("alpha1_rad2_per_rad2", "alpha2_rad2_per_m2", "alpha3_m2_per_m2", "alpha4_m2_per_rad2",
                  "min_trans_m"):
            v = getattr(self, k)
            if not (np.isfinite(v) and v >= 0):
                raise ConfigError(f"odometry.{k} must be >= 0, got {v}")

    @property
    def alphas(self) -> tuple[float, float, float, float]:
        return (self.alpha1_rad2_per_rad2, self.alpha2_rad2_per_m2, self.alpha3_m2_per_m2, self.alpha4_m2_per_rad2)


def decompose(a, b, min_trans_m: float = 0.001) -> np.ndarray:
    """(δrot1, δtrans, δrot2) of the motion from poses a to b ((3,) or (N, 3)) -> (..., 3)."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    dx = b[..., 0] - a[..., 0]
    dy = b[..., 1] - a[..., 1]
    trans = np.hypot(dx, dy)
    heading = np.arctan2(dy, dx)
    rot1 = np.where(trans < min_trans_m, 0.0, angle_diff(heading, a[..., 2]))
    rot2 = angle_diff(angle_diff(b[..., 2], a[..., 2]), rot1)
    return np.stack([rot1, trans, rot2], axis=-1)


def recompose(a, d) -> np.ndarray:
    """Apply increments d = (δrot1, δtrans, δrot2) ((3,) or (N, 3)) to poses a."""
    a = np.asarray(a, dtype=np.float64)
    d = np.asarray(d, dtype=np.float64)
    h = a[..., 2] + d[..., 0]
    x = a[..., 0] + d[..., 1] * np.cos(h)
    y = a[..., 1] + d[..., 1] * np.sin(h)
    t = wrap_angle(a[..., 2] + d[..., 0] + d[..., 2])
    return np.stack([x, y, np.asarray(t)], axis=-1)


def simulate_odometry(gt, params: OdometryParams, rng: np.random.Generator, start=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Cumulative odometry poses (F, 3) for ground-truth poses gt (F, 3).

    Frame 0 is ``start`` (the odometry frame's origin); each later frame composes the noisy
    increment onto the previous odometry pose.
    """
    gt = np.asarray(gt, dtype=np.float64)
    F = gt.shape[0]
    out = np.empty((F, 3))
    out[0] = start
    if F == 1:
        return out
    d = decompose(gt[:-1], gt[1:], params.min_trans_m)  # (F-1, 3)
    a1, a2, a3, a4 = params.alphas
    r1, tr, r2 = d[:, 0], d[:, 1], d[:, 2]
    sd1 = np.sqrt(a1 * r1**2 + a2 * tr**2)
    sdt = np.sqrt(a3 * tr**2 + a4 * (r1**2 + r2**2))
    sd2 = np.sqrt(a1 * r2**2 + a2 * tr**2)
    z = rng.standard_normal((F - 1, 3))
    n1, nt, n2 = r1 + sd1 * z[:, 0], tr + sdt * z[:, 1], r2 + sd2 * z[:, 2]
    # compose the noisy increments onto the start pose: heading before step k is the start heading
    # plus all earlier rotations; each step moves by δtrans along (heading + δrot1)
    th0 = float(out[0, 2])
    before = th0 + np.concatenate([[0.0], np.cumsum(n1 + n2)[:-1]])
    move = before + n1
    out[1:, 0] = out[0, 0] + np.cumsum(nt * np.cos(move))
    out[1:, 1] = out[0, 1] + np.cumsum(nt * np.sin(move))
    out[1:, 2] = wrap_angle(th0 + np.cumsum(n1 + n2))
    return out
