"""Parameters of the hybrid localizer, one named section per policy (DESIGN.md 4.3).

The sections are the ``hybrid:`` part of a config file (:mod:`hybridloc.schema`)::

    hybrid:
      network_every: 1
      gate: {enabled: true, percentile: 70}
      init: {particles: 2000, inflation: 2.0}
      ...

The lost detector's thresholds are the MCL's (``mcl.lost``, :class:`hybridloc.mcl.LostParams`): one
detector serves both. Why each default is what it is (the experiments behind them) is in
``docs/hybrid_params.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from hybridloc.errors import ConfigError
from hybridloc.mcl.globalsearch import SearchParams

__all__ = ["GateParams", "InitParams", "NetworkUpdateParams", "InjectionParams", "SwitchParams", "MoveParams",
           "StatusParams", "SearchParams", "HybridParams"]


def _need(cond: bool, where: str, msg: str) -> None:
    if not cond:
        raise ConfigError(f"hybrid.{where}: {msg}")


@dataclass
class GateParams:
    """The uncertainty gate (seed paper section 3.4: percentile thresholds on u_p and u_q).

    Attributes:
        enabled: False = every network output is accepted (the ``hybrid-nogate`` ablation).
        percentile: which validation-fit threshold of RUN/gate.json to use (100 / 90 / 80 / 70, %).
    """

    enabled: bool = True
    percentile: float = 70.0

    def __post_init__(self):
        _need(0 < self.percentile <= 100, "gate.percentile", f"must be in (0, 100], got {self.percentile}")


@dataclass
class InitParams:
    """(Re-)initialization from an accepted network pose: a Gaussian spread clipped to free space.

    Attributes:
        particles: particles spread at each (re-)initialization.
        inflation: the network's standard deviations are multiplied by this when spreading.
        pos_std_floor_m / yaw_std_floor_rad: lower bounds of the spread (m, rad).
        verify: the cold start is checked against the scan: an accepted network output initializes the
            particles only if a hypothesis drawn around it and refined (the switch check's search,
            ``switch.candidates``) fits the scan at least at the lost detector's level (``mcl.lost``); an
            output the scan does not confirm is passed over (flag ``network_start_rejected``) and the next
            ones are tried. False: the first accepted output initializes as is.
        uniform_after: scans with no confirmed network output (none accepted, or none the scan confirms)
            after which the particles start uniform over free space: a global localization, as amcl's,
            while the network keeps proposing through the mixture proposal and the switch check (0 = wait
            for a confirmed output however long). A network that is never accepted, or never right, in
            this building must not leave the robot without an estimate.
    """

    particles: int = 2000
    inflation: float = 2.0
    pos_std_floor_m: float = 0.25
    yaw_std_floor_rad: float = 0.15
    verify: bool = True
    uniform_after: int = 25

    def __post_init__(self):
        _need(self.particles >= 1, "init.particles", "must be >= 1")
        _need(self.inflation > 0, "init.inflation", "must be > 0")
        _need(isinstance(self.uniform_after, int) and not isinstance(self.uniform_after, bool)
              and self.uniform_after >= 0, "init.uniform_after", "must be an integer >= 0")


@dataclass
class NetworkUpdateParams:
    """The network pose as an extra, heavy-tailed measurement: (1 - ε) N(x; pose*, Σ) + ε U(x).

    Σ comes from u_p / u_q (:func:`hybridloc.hybrid.measurement.prediction_covariance`) with the floors
    below, times ``cov_inflation``. The same Σ serves as the mixture proposal's density and in the
    disagreement test of the lost detector.

    Attributes:
        enabled: use accepted network poses as a measurement update.
        outlier_eps: ε, the weight of the uniform outlier component.
        cov_inflation: variance factor applied to Σ.
        pos_std_floor_m / yaw_std_floor_rad: lower bounds of the standard deviations of Σ (m, rad).
    """

    enabled: bool = True
    outlier_eps: float = 0.3
    cov_inflation: float = 4.0
    pos_std_floor_m: float = 0.05
    yaw_std_floor_rad: float = 0.02

    def __post_init__(self):
        _need(0 <= self.outlier_eps < 1, "network.outlier_eps", "must be in [0, 1)")
        _need(self.cov_inflation > 0, "network.cov_inflation", "must be > 0")


@dataclass
class InjectionParams:
    """The mixture proposal (Mixture-MCL, Thrun et al. 2001): a fraction φ of the particles is drawn from
    the network's distribution q; every weight is divided by the mixture density (1 - φ) π + φ q over
    the predicted prior π (a Gaussian KDE of the predicted particles plus a kidnap floor).

    Attributes:
        fraction: φ for outputs the gate accepted.
        rejected_fraction: φ for outputs it rejected (a proposal only: it adds no evidence; 0 = ignored).
        when_agreeing: also inject while tracking when the network pose agrees with the estimate
            (within ``mcl.lost.disagree_mahalanobis`` and within ``agree_dist_m``).
        agree_dist_m: a network pose farther than this (m) from the estimate is injected even when its
            Mahalanobis distance agrees (a broad network distribution "agrees" with a look-alike place).
        kidnap_prior: ε_k, prior probability per step that the robot was moved (uniform floor of π).
        kde_bandwidth_m / kde_bandwidth_rad: kernel size of the KDE of π (m, rad).
        kde_subsample: particles (drawn without replacement) that carry the KDE of π.
    """

    fraction: float = 0.05
    rejected_fraction: float = 0.05
    when_agreeing: bool = False
    agree_dist_m: float = 1.0
    kidnap_prior: float = 0.01
    kde_bandwidth_m: float = 0.3
    kde_bandwidth_rad: float = 0.2
    kde_subsample: int = 64

    def __post_init__(self):
        _need(0 <= self.fraction < 1, "injection.fraction", "must be in [0, 1)")
        _need(0 <= self.rejected_fraction < 1, "injection.rejected_fraction", "must be in [0, 1)")
        _need(self.agree_dist_m >= 0, "injection.agree_dist_m", "must be >= 0")
        _need(0 < self.kidnap_prior < 1, "injection.kidnap_prior", "must be in (0, 1)")
        _need(self.kde_bandwidth_m > 0 and self.kde_bandwidth_rad > 0, "injection.kde_bandwidth_*", "must be > 0")
        _need(self.kde_subsample >= 1, "injection.kde_subsample", "must be >= 1")


@dataclass
class SwitchParams:
    """The switch check: a suspect estimate is replaced by a network hypothesis only if that hypothesis,
    refined on the scan, explains the scan better than the estimate refined the same way.

    Attributes:
        margin: the hypothesis must beat the estimate's fit by this (mean per-beam log-likelihood).
        candidates: poses drawn from the network's distribution for the check.
        refine_rounds: coarse-to-fine rounds; each draws ``candidates // 2`` poses around the
            ``refine_keep`` best so far with the step halved.
        refine_keep: best candidates kept per round.
        refine_step_m / refine_step_rad: the first round's step (m, rad).
        estimate_jitter_m / estimate_jitter_rad: spread of the ``candidates // 4`` poses drawn around
            the estimate to refine it like for like (m, rad).
        confirmations: consecutive frames on which the hypothesis (carried by odometry, refined
            locally) must beat the estimate before the switch.
        network_confirmations: look-alike places (:mod:`hybridloc.hybrid.recovery`): a hypothesis that fits
            the scan as well as the estimate (at most one nat of the filter's scan likelihood below it,
            :data:`hybridloc.hybrid.recovery.NETWORK_NATS`; at least at the lost level) while the network
            disagrees with the estimate wins after this many more accepted network outputs agree with it and
            none with the estimate (0 = off: only a hypothesis that beats the estimate on the scan wins). Mixture
            networks (K > 1) only: a one-pose network's outputs never decide between look-alikes.
        far_checks: also check far network outputs (:meth:`hybridloc.hybrid.recovery.SwitchCheck.observe_far`):
            each run of ``lost.disagree_after`` accepted outputs with every mode farther than
            ``injection.agree_dist_m`` from an estimate that is not suspect buys one scan-hypothesis check. Off by
            default: on Intel it made 1 false re-initialization (docs/hybrid_params.md).
        half_turns: also draw each check's candidates around every accepted mode turned by half a turn (same
            position, heading + π; :mod:`hybridloc.hybrid.recovery`): a network places the robot in a corridor more
            often than it tells which way the robot faces. Off by default: in the hotel it bought no recovery and
            made 3 more wrong switches on the test split (21 against the no-gate ablation's 18;
            docs/hybrid_params.md), though 16 fewer on the held-out validation split.
        hold_jumps: hold the track the estimate left when the filter moved it farther than
            ``injection.agree_dist_m`` (or turned it by more than 45°) without a re-initialization, and go back to
            it on a frame where it beats the estimate by ``margin`` (:mod:`hybridloc.hybrid.held`).
        confirm_samples: poses (the carried hypothesis and jittered copies) evaluated per confirmation.
        confirm_jitter_m / confirm_jitter_rad: their spread (m, rad).
        pos_std_m / yaw_std_rad: spread of the particles around a verified hypothesis (m, rad).
    """

    margin: float = 0.3
    candidates: int = 1000
    refine_rounds: int = 2
    refine_keep: int = 10
    refine_step_m: float = 0.2
    refine_step_rad: float = 0.1
    estimate_jitter_m: float = 0.1
    estimate_jitter_rad: float = 0.05
    confirmations: int = 1
    network_confirmations: int = 3
    far_checks: bool = False
    half_turns: bool = False
    hold_jumps: bool = True
    confirm_samples: int = 64
    confirm_jitter_m: float = 0.05
    confirm_jitter_rad: float = 0.03
    pos_std_m: float = 0.15
    yaw_std_rad: float = 0.08

    def __post_init__(self):
        _need(self.candidates >= 1, "switch.candidates", "must be >= 1")
        _need(self.refine_rounds >= 0, "switch.refine_rounds", "must be >= 0")
        _need(self.refine_keep >= 1, "switch.refine_keep", "must be >= 1")
        _need(self.confirmations >= 1, "switch.confirmations", "must be >= 1")
        _need(isinstance(self.network_confirmations, int) and not isinstance(self.network_confirmations, bool)
              and self.network_confirmations >= 0, "switch.network_confirmations", "must be an integer >= 0")
        _need(self.confirm_samples >= 1, "switch.confirm_samples", "must be >= 1")
        _need(self.pos_std_m > 0 and self.yaw_std_rad > 0, "switch.pos_std_m / yaw_std_rad", "must be > 0")


@dataclass
class MoveParams:
    """Resample-move (:meth:`hybridloc.mcl.MonteCarloLocalizer.move`) after each (re-)initialization and
    after each jump of the estimate, so the cloud climbs to the scan's optimum.

    Attributes:
        steps: filter steps that run it after a (re-)initialization or a jump (0 = off).
        jump_m: an estimate farther than this (m) from the previous one carried by odometry is a jump.
        iterations: Metropolis–Hastings steps per particle in each of those steps.
        pos_std_m / yaw_std_rad: their random-walk step sizes (m, rad).
    """

    steps: int = 8
    jump_m: float = 0.5
    iterations: int = 2
    pos_std_m: float = 0.05
    yaw_std_rad: float = 0.02

    def __post_init__(self):
        _need(self.steps >= 0 and self.iterations >= 0, "move.steps / iterations", "must be >= 0")
        _need(self.pos_std_m > 0 and self.yaw_std_rad > 0, "move.*_std", "must be > 0")


@dataclass
class StatusParams:
    """How long 'recovering' lasts after a (re-)initialization.

    Attributes:
        recovering_steps: status stays 'recovering' this many steps, unless the particle spread is
            already below ``converged_std_m``.
        converged_std_m: position std (m) under which the filter counts as converged.
    """

    recovering_steps: int = 16
    converged_std_m: float = 0.3

    def __post_init__(self):
        _need(self.recovering_steps >= 0, "status.recovering_steps", "must be >= 0")
        _need(self.converged_std_m > 0 and math.isfinite(self.converged_std_m), "status.converged_std_m",
              "must be finite and > 0")


@dataclass
class HybridParams:
    """Everything the :class:`~hybridloc.hybrid.HybridLocalizer` adds to the MCL.

    Attributes:
        network_every: run the network every k-th step (1 = every frame).
        gate, init, network, injection, switch, move, status: the policies' parameters.
        search: the global scan search that proposes places while the scan fit is low
            (:class:`~hybridloc.mcl.globalsearch.SearchParams`, :mod:`hybridloc.hybrid.search`).
    """

    network_every: int = 1
    gate: GateParams = field(default_factory=GateParams)
    init: InitParams = field(default_factory=InitParams)
    network: NetworkUpdateParams = field(default_factory=NetworkUpdateParams)
    injection: InjectionParams = field(default_factory=InjectionParams)
    switch: SwitchParams = field(default_factory=SwitchParams)
    move: MoveParams = field(default_factory=MoveParams)
    status: StatusParams = field(default_factory=StatusParams)
    search: SearchParams = field(default_factory=SearchParams)

    def __post_init__(self):
        _need(self.network_every >= 1, "network_every", "must be >= 1")
