"""The one lost detector, used by the MCL and by the hybrid localizer alike (DESIGN.md 4.3).

Two kinds of evidence make an estimate *suspect*:

* **scan fit**: the mean per-beam log-likelihood of the scan at the estimate
  (:attr:`hybridloc.mcl.Estimate.fit`) below a threshold on ``fit_after`` consecutive filter steps
  (hysteresis: one cluttered scan of a real environment does not make a good track suspect). The
  threshold sits ``fit_fraction`` of the way from the likelihood field's floor (a beam the map does not
  explain, log(z_rand / range_max)) to its peak (a beam ending on an obstacle), so it follows the
  sensor and the model: with the default model it is −2.1 per beam for a 12 m LiDAR and −3.0 for an
  80 m one (0.55 sits between the −2.0 the simulated worlds' kidnap runs were tuned with and the −3.0 that
  kept the real Intel log free of false re-initializations) (:meth:`hybridloc.mcl.LikelihoodField.fit_level`);
* **network disagreement** (only where a network exists): ``disagree_after`` consecutive accepted
  network poses farther than ``disagree_mahalanobis`` from the estimate (Mahalanobis distance, 3 dof,
  both covariances summed).

The MCL feeds the fit after each filter step and reports status ``lost`` on a low fit; the hybrid
localizer feeds the network poses and reads both verdicts. A second estimate within the same filter
step (after a resample-move) *re-judges* that step instead of counting it again.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hybridloc.errors import ConfigError
from hybridloc.geometry import angle_diff

__all__ = ["LostParams", "LostDetector", "mahalanobis", "MAHALANOBIS_REG"]

#: Variance (m², m², rad²) added to the summed covariance before inverting it in :func:`mahalanobis`,
#: so that two near-certain poses (a converged cloud, a tight network output) stay comparable.
MAHALANOBIS_REG = 1e-4


@dataclass
class LostParams:
    """When the estimate is suspect.

    Attributes:
        fit_fraction: where between the likelihood field's floor (0) and peak (1) the scan fit (mean
            per-beam log-likelihood at the estimate) counts as low.
        fit_after: that many consecutive low filter steps make the estimate suspect (status 'lost'); the
            MCL-alone tracking config (configs/mcl/default.yaml) uses 3 with -2.5, so one cluttered real scan
            does not make a good track read 'lost'.
        disagree_mahalanobis: an accepted network pose farther than this (Mahalanobis, 3 dof) from the
            estimate disagrees with it (hybrid only).
        disagree_after: that many consecutive disagreeing accepted network poses make the estimate suspect.
    """

    fit_fraction: float = 0.55
    fit_after: int = 1
    disagree_mahalanobis: float = 4.0
    disagree_after: int = 3

    def __post_init__(self):
        for name in ("fit_after", "disagree_after"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ConfigError(f"lost.{name}: must be an integer >= 1, got {v!r}")
        if not 0.0 <= self.fit_fraction <= 1.0:
            raise ConfigError(f"lost.fit_fraction: must be in [0, 1], got {self.fit_fraction}")
        if not self.disagree_mahalanobis > 0:
            raise ConfigError(f"lost.disagree_mahalanobis: must be > 0, got {self.disagree_mahalanobis}")


def mahalanobis(pose, cov, est_pose, est_cov) -> float:
    """Mahalanobis distance (3 dof) between pose (3,) with cov (3, 3) and est_pose (3,) with est_cov (3, 3):
    sqrt(dᵀ (cov + est_cov + MAHALANOBIS_REG·I)⁻¹ d), heading difference wrapped."""
    d = np.asarray(pose, dtype=np.float64) - est_pose
    d[2] = angle_diff(pose[2], est_pose[2])
    s = cov + est_cov + np.diag([MAHALANOBIS_REG] * 3)
    return float(math.sqrt(max(d @ np.linalg.solve(s, d), 0.0)))


class LostDetector:
    """Counts consecutive low-fit filter steps and consecutive disagreeing network poses.

    Args:
        params: :class:`LostParams`.
    """

    def __init__(self, params: LostParams | None = None):
        self.params = params or LostParams()
        self.reset()

    def reset(self) -> None:
        """Forget all evidence (after a (re-)initialization)."""
        self.low_fit_steps = 0
        self._low_before_step = 0
        self.disagreements = 0

    def observe_fit(self, fit: float, threshold: float, same_step: bool = False) -> None:
        """The scan fit of a new filter step's estimate against the threshold (per beam) of the likelihood
        field in use; ``same_step=True`` re-judges the latest step."""
        if not same_step:
            self._low_before_step = self.low_fit_steps
        low = not (fit >= threshold)
        self.low_fit_steps = self._low_before_step + 1 if low else 0

    def observe_network(self, distance: float) -> None:
        """The Mahalanobis distance of an accepted network pose to the estimate (see :func:`mahalanobis`)."""
        self.disagreements = self.disagreements + 1 if distance > self.params.disagree_mahalanobis else 0

    @property
    def low_fit(self) -> bool:
        """True after ``fit_after`` consecutive low-fit filter steps."""
        return self.low_fit_steps >= self.params.fit_after

    @property
    def disagreeing(self) -> bool:
        """True after ``disagree_after`` consecutive disagreeing network poses."""
        return self.disagreements >= self.params.disagree_after

    @property
    def suspect(self) -> bool:
        """Either kind of evidence."""
        return self.low_fit or self.disagreeing
