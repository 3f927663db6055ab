"""Augmented MCL's short- and long-term scan-fit averages w_fast / w_slow (PR table 8.3), log domain.

After each scan update the average likelihood Σ w p(z|x) (per beam) feeds two exponential filters;
``1 - w_fast / w_slow`` is the probability with which each particle is replaced by a uniform pose at
the next resampling (capped at ``max_inject_fraction``).
"""

from __future__ import annotations

import math

import numpy as np

from hybridloc.mcl.params import AugmentedParams
from hybridloc.mcl.weights import log_sum_exp2

__all__ = ["AugmentedTracker"]


class AugmentedTracker:
    """w_slow / w_fast of augmented MCL (inactive unless ``params.enabled``)."""

    def __init__(self, params: AugmentedParams):
        self.params = params
        self.reset()

    def reset(self) -> None:
        self.log_w_slow: float | None = None
        self.log_w_fast: float | None = None

    def update(self, log_w: np.ndarray, log_lik: np.ndarray, n_beams: float) -> None:
        """Normalized log-weights (N,) before the scan update, its log-likelihoods (N,), and the number of
        beams the scan counts for: the effective number of independent beams of a tempered scan
        (weight x K), so that tempering does not shrink the averages' reaction to a kidnap."""
        ap = self.params
        if not ap.enabled:
            return
        lw_avg = log_sum_exp2(log_w, log_lik) / n_beams  # log of Σ w p(z|x), per counted beam
        if self.log_w_slow is None:
            self.log_w_slow = self.log_w_fast = lw_avg
            return
        self.log_w_slow = float(np.logaddexp(math.log1p(-ap.alpha_slow) + self.log_w_slow,
                                             math.log(ap.alpha_slow) + lw_avg))
        self.log_w_fast = float(np.logaddexp(math.log1p(-ap.alpha_fast) + self.log_w_fast,
                                             math.log(ap.alpha_fast) + lw_avg))

    def inject_probability(self) -> float:
        """max(0, 1 - w_fast / w_slow), capped at ``max_inject_fraction`` (0 when off or not started)."""
        ap = self.params
        if not ap.enabled or self.log_w_slow is None:
            return 0.0
        return float(min(ap.max_inject_fraction, max(0.0, 1.0 - math.exp(self.log_w_fast - self.log_w_slow))))
