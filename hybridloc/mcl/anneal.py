"""Adaptive tempering of the first scans after a global start (``MCLParams.anneal_ess_fraction``).

A uniform cloud over a building meets its first scan with almost no particle near the truth: the full
scan likelihood (a few hundred beams) puts nearly all the weight on the few particles that happen to fit
best, resampling keeps copies of those alone, and KLD sampling shrinks the set to its minimum around a
place that may be wrong, from which it never recovers (``hybridloc bench globalloc``: 1M particles
collapsed to 2,000 on a place 185 m off after the first scan).

Annealed importance sampling (Neal 2001; adaptive tempering as in Jasra et al. 2011, the annealed particle
filter of Deutscher et al. 2000) takes the evidence in slices instead: each scan's log-likelihood is scaled
by the largest β in (0, 1] that keeps the effective sample size at least ``fraction`` of its value before
the scan. The cloud narrows by at most that factor per scan, resampling keeps many distinct particles, and
the robot's motion between scans (which moves look-alike places apart) gets a say. The first scan taken
whole (β = 1), or an estimate whose heaviest cluster holds 90 % of the weight and fits the scan, ends the
global start; from then on the filter is plain MCL. (Without the second rule a set small for the scan's
information stays tempered for good: with 200 particles a full scan halves the ESS even while tracking.)
The hybrid's uniform start does not temper (``HybridLocalizer._initialize_uniform``, docs/hybrid_params.md). β
is found by bisection in log β on the ESS of all particles (a subsample misses the few particles that carry the
weight and overstates the ESS), one fused pass per try (its exp written out, :mod:`hybridloc.vecmath`: 4.6 ms at
1M particles): 18 tries, only while the global start lasts.
"""

from __future__ import annotations

import math

import numpy as np

from hybridloc.mcl.weights import tempered_exp_sums

__all__ = ["GlobalAnneal", "tempering_beta", "ess_tempered", "BETA_MIN", "CONVERGED_WEIGHT"]

CONVERGED_WEIGHT = 0.9  # the heaviest cluster's share of the weight that ends a global start
BETA_MIN = 1e-9  # the smallest scale searched: a scan counts for at least this share of itself
_BISECTIONS = 16  # in log β over [BETA_MIN, 1]: β to within a factor 1.00032


def ess_tempered(log_w, log_lik, beta):
    """ESS = (Σ w)² / Σ w² of the weights exp(log_w + β log_lik) over all (N,) particles (0 when all are -inf)."""
    m, s1, s2 = tempered_exp_sums(log_w, log_lik, float(beta))
    return 0.0 if m == -np.inf else s1 * s1 / s2


def tempering_beta(log_w: np.ndarray, log_lik: np.ndarray, fraction: float) -> float:
    """The largest β in [BETA_MIN, 1] with ESS(log_w + β log_lik) >= fraction · ESS(log_w), over all particles
    (log_w, log_lik (N,); NaN log-likelihoods count as -inf); 1.0 when the whole scan keeps it, BETA_MIN when
    even that does not. Bisection in log β (the scale spans orders of magnitude), one fused pass per try."""
    lw = np.ascontiguousarray(log_w, dtype=np.float64)
    ll = np.ascontiguousarray(np.where(np.isnan(log_lik), -np.inf, log_lik), dtype=np.float64)
    target = fraction * ess_tempered(lw, ll, 0.0)
    if ess_tempered(lw, ll, 1.0) >= target:
        return 1.0
    lo, hi = math.log(BETA_MIN), 0.0  # ESS(lo) >= target is taken; ESS(hi) < target
    for _ in range(_BISECTIONS):
        mid = 0.5 * (lo + hi)
        if ess_tempered(lw, ll, math.exp(mid)) >= target:
            lo = mid
        else:
            hi = mid
    return math.exp(lo)


class GlobalAnneal:
    """The tempering state of one localizer: on from :meth:`start` (a global start) until a scan is taken
    whole; ``fraction`` 0 turns it off."""

    def __init__(self, fraction: float):
        self.fraction = float(fraction)
        self.active = False
        self.beta = 1.0

    def start(self) -> None:
        self.active = self.fraction > 0
        self.beta = 1.0

    def stop(self) -> None:
        self.active = False

    def observe_cluster(self, weight: float, fits: bool) -> None:
        """End the global start once the heaviest cluster holds :data:`CONVERGED_WEIGHT` of the weight and its
        estimate ``fits`` the scan (at the lost detector's level): with one place left there is no multi-modal
        cloud to protect, and a set too small for the scan's information would otherwise stay tempered for good
        (every full scan halves its ESS). The fit matters: on a small map a uniform cloud is one connected
        cluster of bins, whose mean pose fits nothing."""
        if self.active and fits and weight >= CONVERGED_WEIGHT:
            self.active = False

    def observe_count(self, n: int, kld_min: int | None) -> None:
        """End the global start once KLD sampling has shrunk the set to its minimum (``kld_min``; None: no KLD):
        the bound says the cloud fills only a few bins, i.e. a few compact hypotheses with many particles each,
        which is what the tempering was for. From there each scan's whole evidence decides between them; tempered
        on, β stays near the within-hypothesis collapse (0.05–0.1 for 2,000 particles and 60 beams), so a scan
        counts for a tenth or less between look-alike places. ``hybridloc bench globalloc --global-trials 4``:
        the one trial that converges does so at step 40 with this rule, at step 77 without it."""
        if self.active and kld_min is not None and n <= kld_min:
            self.active = False

    def apply(self, log_w: np.ndarray, log_lik: np.ndarray, flag) -> np.ndarray:
        """The scan log-likelihoods (N,) to add to the log-weights (N,): scaled by β while a global start lasts
        (``flag('annealed')`` is called then), as given otherwise."""
        if not self.active or log_w.shape[0] < 2:
            return log_lik
        self.beta = tempering_beta(log_w, log_lik, self.fraction)
        if self.beta >= 1.0:
            self.active = False
            return log_lik
        flag("annealed")
        return log_lik * self.beta
