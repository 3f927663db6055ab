"""The switch check: a suspect estimate is replaced only by a network hypothesis that explains the scan
better (DESIGN.md 4.3), so a confidently wrong network output in a symmetric corridor does not throw
away a correct track.

When the lost detector says the estimate is suspect and an accepted network pose is at hand, candidate
poses are drawn from the network's distribution and refined coarse to fine on the scan; the estimate
is refined the same way (like with like: a correct but slightly offset estimate in clutter fits worse
than a refined look-alike elsewhere). If the best candidate beats the estimate by ``switch.margin``
(mean per-beam log-likelihood), it becomes a pending :class:`Hypothesis`, carried by odometry and
refined locally on each following frame until it has won ``switch.confirmations`` frames in a row.

**Look-alike places** (``switch.network_confirmations``): where the map repeats (a hotel's rooms every 4 m), a
kidnap can leave the estimate on a look-alike of the true place. The scan fits there as well as at the truth,
so no hypothesis can beat it by the margin, and only the network can tell the places apart. A hypothesis that
fits the scan about as well as the estimate (at most :data:`NETWORK_NATS` of the filter's own scan evidence
below it, and at least at the lost detector's level) while the network disagrees with the estimate is
therefore kept as a *network* hypothesis: it is carried and refined like the others, must keep that fit on
every frame, and wins once ``network_confirmations`` more accepted network outputs agree with it (an accepted
mode within ``disagree_mahalanobis`` of it) and none agrees with the estimate. One accepted output that agrees
with the estimate drops it. Together with the lost detector's ``disagree_after`` disagreeing outputs that made
the estimate suspect, a switch of this kind needs ``disagree_after + network_confirmations`` accepted outputs
in a row that point away from the estimate, and a place that explains the scan where they point. Only a
mixture network (K > 1) votes: a one-pose network cannot name the places it cannot tell apart, so its
disagreement may be an average between them (the localizer passes no votes for it). "About as well" is
measured in the filter's own currency: a fit difference Δ (mean per-beam log-likelihood) is Δ · ``fits.nats``
nats of the tempered scan likelihood the particles are weighed by (:class:`~hybridloc.mcl.likelihood.ScanFit`;
about 48 in the hotel corridor), and the scan may prefer the estimate by at most one nat (a likelihood ratio
of e): the network decides where the scan cannot tell the places apart, never against it. With the switch
margin (0.3 per beam, about 14 nats there) as the tolerance instead, a hotel K = 4 network made 6 false
re-initializations in 500 kidnaps; of its 92 look-alike switches, the 49 that put a wrong estimate right all
had the refined hypothesis fitting at least as well as the estimate (0.00 to +0.29 per beam), the 10 that
moved a correct estimate away all fitted worse (−0.14 to −0.01).

**Turned look-alikes**: a look-alike that faces the other way from the estimate (headings more than 90° apart:
the corridor walked the other way, a point-symmetric floor plan) gets the tolerance with its sign turned: the
scan must prefer it by :data:`NETWORK_NATS`. Which way the robot faces is what a small network gets wrong first
away from its training runs (hotel, seed-1 K = 4 network: accepted modes within 2 m of the truth but turned
more than 90° are 3.8 % on the validation split, 29.5 % on the test split). Of that network's look-alike switches
in 500 held-out validation kidnaps, the 33 to a turned look-alike the scan preferred by less than one nat repaired
none (30 went from one wrong place to another, 3 started from a correct estimate), while the 47 repairs were same-facing
(11) or turned and preferred by 1.04 nats or more (36); on the test split the 4 switches that moved a correct
estimate onto a look-alike were all turned, at −0.5 to −0.2 nats, and the 7 repairs the scan could not tell
(below one nat) all same-facing.

**Modes facing the wrong way** (``switch.half_turns``, off by default; the figures are in docs/network_modes.md): a
network places the robot in a corridor more often than it tells which way the robot faces there. With it on, each
check also draws its candidates around every accepted mode turned by half a turn (same position, heading + π), and
takes the turned hypothesis where the scan prefers it to the modes' own by :data:`NETWORK_NATS`: a scan hypothesis
like any other, or, where the scan cannot tell it from the estimate, a network hypothesis voted for (and dropped) by
modes turned the same way. In the hotel's test split it made more wrong switches than the no-gate ablation.

**Places from the scan alone**: :meth:`SwitchCheck.propose_scan` (:mod:`hybridloc.hybrid.search`).

**A broad network output far from the estimate** (:meth:`SwitchCheck.observe_far`, ``switch.far_checks``, off
by default: on the real Intel log it made 1 false re-initialization and 3 more wrong switches in 24 kidnaps
while recovering 22 against 19; the count is kept either way, a check runs only when it is on): the lost detector's
Mahalanobis test lets an output with a wide covariance "agree" with an estimate metres away (office, a
K = 1 output 0.7 m from the truth with u_p = 4 m² against an estimate 4.7 m off, for the whole 10 s after a
kidnap: never suspect, never checked). The mixture proposal already treats a mode farther than
``injection.agree_dist_m`` as disagreeing whatever its Mahalanobis distance; the switch check applies the same
test: each run of ``lost.disagree_after`` accepted outputs in a row with every accepted mode that far (the
3rd, 6th, 9th, ... far output) buys one check of the output's hypotheses, as for a suspect estimate but
only as scan hypotheses (they must beat the estimate's fit by the margin) and with a quarter of the
candidates (:data:`FAR_SHARE`): a far output does not make the estimate suspect and does not open a
look-alike vote. (A poor network is far from a correct track on most frames: checking each, with every candidate,
raised the lost check's p95 from 0.3 to 18.6 ms in a hotel trial.)
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from hybridloc.geometry import angle_diff, compose, relative, wrap_angle
from hybridloc.hybrid.params import InjectionParams, SwitchParams
from hybridloc.mcl.lost import LostParams, mahalanobis

__all__ = ["Hypothesis", "Switch", "SwitchCheck", "MIN_DRAWS", "FAR_SHARE", "NETWORK_NATS", "half_turned", "may_vote",
           "network_tolerance"]

#: Fewest poses a refinement round or the estimate's like-for-like refinement draws.
MIN_DRAWS = 10
#: The share of ``switch.candidates`` a check of far network outputs draws (module docstring).
FAR_SHARE = 0.25
#: A network hypothesis may fit the scan worse than the estimate by at most this much of the filter's scan
#: log-likelihood (nats; module docstring): where the scan prefers the estimate, the network does not decide.
NETWORK_NATS = 1.0


class _Frame(NamedTuple):
    """What one frame's check compares hypotheses with: the estimate (3,) and its covariance (3, 3) or None, and
    the lost detector's fit level (mean per-beam log-likelihood)."""

    est_pose: np.ndarray
    est_cov: np.ndarray | None
    level: float


def network_nats_fit(fits) -> float:
    """:data:`NETWORK_NATS` of the filter's scan likelihood as a difference of mean per-beam fit: ``fits.nats`` nats
    per unit fit (0 for a scan without beams)."""
    return NETWORK_NATS / fits.nats if fits.nats > 0 else 0.0


def network_tolerance(fits, pose, est_pose) -> float:
    """How much worse than the estimate a network hypothesis at ``pose`` (3,) may fit this frame's scan (mean per-beam
    log-likelihood): :func:`network_nats_fit`. Negative for a hypothesis facing the other way from ``est_pose`` (3,)
    (headings more than 90° apart): the scan must then prefer it by that much (turned look-alikes, module docstring)."""
    tol = network_nats_fit(fits)
    return -tol if abs(angle_diff(pose[2], est_pose[2])) > math.pi / 2 else tol


@dataclass
class Hypothesis:
    """A network hypothesis under test.

    Attributes:
        pose: (3,) its refined pose (m, m, rad) at odometry ``odom``.
        odom: (3,) the odometry pose when it was last refined.
        confirmations: consecutive frames on which it explained the scan better than the estimate.
        why: what made the estimate suspect ('scan fit' or 'N disagreeing network poses').
        votes: for a network hypothesis (``by_network``), the accepted network outputs since its proposal
            that agreed with it and not with the estimate.
        by_network: True when the scan could not tell it from the estimate (a look-alike place) and the
            network's outputs decide (module docstring).
        turned: drawn around an accepted mode turned by half a turn (``switch.half_turns``): the network's
            outputs vote for it with their modes turned the same way.
        source: where its poses came from: 'network', or 'scan search' (:mod:`hybridloc.hybrid.search`).
    """

    pose: np.ndarray
    odom: np.ndarray
    confirmations: int
    why: str
    votes: int = 0
    by_network: bool = False
    turned: bool = False
    source: str = "network"


@dataclass
class Switch:
    """A verified hypothesis: switch to ``hypothesis.pose``. ``fit`` is its scan fit, ``estimate_fit`` the
    (refined) estimate's fit it beat, both mean per-beam log-likelihoods."""

    hypothesis: Hypothesis
    fit: float
    estimate_fit: float

    @property
    def pose(self) -> np.ndarray:
        """(3,) where the particles go: the hypothesis's refined pose."""
        return self.hypothesis.pose

    def reason(self) -> str:
        """The re-initialization's reason text."""
        h = self.hypothesis
        if h.by_network:
            return (f"reinit: {h.why}; look-alike place: the network hypothesis fits the scan as well "
                    f"({self.fit:.2f} vs {self.estimate_fit:.2f} per beam) and {h.votes} more accepted network "
                    f"outputs agreed with it")
        return (f"reinit: {h.why}; {h.source} hypothesis fits the scan better on {h.confirmations} frames "
                f"({self.fit:.2f} vs {self.estimate_fit:.2f} per beam)")


def half_turned(comps) -> list:
    """The components [(pose (3,), cov (3, 3), weight)] with every pose turned by half a turn (heading + π)."""
    return [(np.array([m[0], m[1], wrap_angle(m[2] + math.pi)]), c, w) for m, c, w in comps]


def may_vote(prediction) -> bool:
    """Whether a network output may decide between look-alike places (``switch.network_confirmations``): only a
    mixture network's (K > 1). A one-pose network cannot name the places it cannot tell apart, so its
    disagreement with the estimate may be an average between them (hotel, K = 1 allowed to vote: 3 false
    re-initializations and 59 wrong switches in 500 kidnaps)."""
    return len(getattr(prediction, "modes", ())) > 1


class SwitchCheck:
    """Proposes, confirms and verifies network hypotheses against the estimate.

    Args:
        params: :class:`~hybridloc.hybrid.params.SwitchParams`.
        free: ``free(xy (M, 2)) -> (M,) bool``, the map's free space.
        rng: the localizer's generator.
        disagree_mahalanobis: an accepted network mode within this Mahalanobis distance (3 dof) of a pose
            agrees with it (the lost detector's ``disagree_mahalanobis``).
        far_m, far_after: ``far_after`` accepted outputs in a row with every mode farther than ``far_m`` (m) from
            the estimate are checked as scan hypotheses though the estimate is not suspect (module docstring;
            the localizer passes ``injection.agree_dist_m`` and ``lost.disagree_after``).
    """

    def __init__(self, params: SwitchParams, free: Callable, rng: np.random.Generator,
                 disagree_mahalanobis: float = LostParams.disagree_mahalanobis,
                 far_m: float = InjectionParams.agree_dist_m, far_after: int = LostParams.disagree_after):
        self.params = params
        self.free = free
        self.rng = rng
        self.disagree_mahalanobis = float(disagree_mahalanobis)
        self.far_m, self.far_after = float(far_m), int(far_after)
        self.far_candidates = max(int(params.candidates * FAR_SHARE), MIN_DRAWS)
        self.pending: Hypothesis | None = None
        self.far = 0

    def reset(self) -> None:
        """Drop the pending hypothesis and the far count (after a (re-)initialization)."""
        self.pending = None
        self.far = 0

    def observe_far(self, comps, est_pose) -> bool:
        """Count consecutive accepted outputs whose every component [(pose (3,), cov, weight)] lies farther than
        ``far_m`` from ``est_pose`` (3,) (``comps`` None, no accepted output, leaves the count); True when this
        output completes a run of ``far_after`` (the count a positive multiple of it)."""
        if comps is None:
            return False
        far = all(math.dist(m[:2], est_pose[:2]) > self.far_m for m, _, _ in comps)
        self.far = self.far + 1 if far else 0
        return far and self.far % self.far_after == 0

    def check(self, fits: Callable, est_pose, est_fit: float, odom, comps=None,
              why: str | None = None, flags: list | None = None, *, votes=None, est_cov=None,
              level: float = -np.inf, suspect: bool = True) -> Switch | None:
        """One frame of the check.

        Args:
            fits: a :class:`~hybridloc.mcl.likelihood.ScanFit`, ``fits(poses (M, 3)) -> (M,)`` the scan fit of
                this frame's scan at poses; its ``nats`` scale the network hypothesis's tolerance
                (:func:`network_tolerance`).
            est_pose, est_fit: the estimate (3,) and its scan fit.
            odom: (3,) this frame's odometry.
            comps: this frame's accepted network components [(pose (3,), cov (3, 3), weight)] (one for a one-mode
                network, one per accepted mode of a mixture), or None (no output accepted). Hypotheses are
                proposed from them when the estimate is ``suspect`` or, with ``switch.far_checks``, the outputs have
                been far from it (:meth:`observe_far`); each component's hypothesis is refined on its own.
            why: what made the estimate suspect (for the reason text).
            flags: ``network_hypothesis_rejected`` is appended when a hypothesis loses.
            votes: this frame's accepted network components (as ``comps``), whether or not the estimate is
                suspect, or None (no output accepted, or a network whose outputs may not decide between
                look-alikes): they confirm or drop a network hypothesis, and none is proposed without them.
            est_cov: (3, 3) the estimate's covariance (for the agreement of ``votes`` with the estimate).
            level: the lost detector's fit level (mean per-beam log-likelihood): a network hypothesis must
                fit at least this well.
            suspect: the lost detector's verdict. Only a suspect estimate opens a network hypothesis (look-alike
                places); far outputs alone propose scan hypotheses.

        Returns:
            a :class:`Switch` when a hypothesis is verified, else None.
        """
        flags = [] if flags is None else flags
        cur = float(est_fit) if np.isfinite(est_fit) else -np.inf
        ctx = _Frame(np.asarray(est_pose, dtype=np.float64), est_cov, float(level))
        if self.pending is not None and not self._confirm(fits, cur, odom, votes, ctx):
            self.pending = None
            flags.append("network_hypothesis_rejected")
        far = self.observe_far(comps, ctx.est_pose) and self.params.far_checks
        if self.pending is None and comps and suspect:
            cur = self._propose(fits, cur, odom, comps, why, flags, ctx, votes)
        elif self.pending is None and comps and far:
            why = f"{self.far} network poses > {self.far_m:g} m away"
            cur = self._propose(fits, cur, odom, comps, why, flags, ctx, None, self.far_candidates)
        if self.pending is not None and self._won(self.pending):
            h, self.pending = self.pending, None
            return Switch(h, float(fits(h.pose[None])[0]), cur)
        return None

    def propose_scan(self, fits, est_pose, est_fit: float, odom, comps, why: str, flags: list) -> None:
        """Propose a scan hypothesis (never a look-alike vote) from components [(pose, cov, weight)] that did not
        come from the network (:mod:`hybridloc.hybrid.search`), as :meth:`check` does for a suspect estimate."""
        if self.pending is None and comps:
            self._propose(fits, float(est_fit) if np.isfinite(est_fit) else -np.inf, odom, comps, why, flags,
                          _Frame(np.asarray(est_pose, dtype=np.float64), None, -np.inf), None)
            if self.pending is not None:
                self.pending.source = "scan search"

    def _won(self, h: Hypothesis) -> bool:
        p = self.params
        if h.by_network:
            return h.votes >= p.network_confirmations
        return h.confirmations >= p.confirmations

    def hypothesis_cov(self) -> np.ndarray:
        """(3, 3) the spread of a hypothesis, and of the particles around a verified one (m², m², rad²)."""
        p = self.params
        return np.diag([p.pos_std_m**2, p.pos_std_m**2, p.yaw_std_rad**2])

    def _agrees(self, pose, cov, comps) -> bool:
        """Whether an accepted network component lies within ``disagree_mahalanobis`` of pose (3,) with cov."""
        return any(mahalanobis(m, c, pose, cov) <= self.disagree_mahalanobis for m, c, _ in comps)

    def _confirm(self, fits, cur: float, odom, votes, ctx: _Frame) -> bool:
        """Carry the pending hypothesis by odometry, refine it locally; True if it still holds: a scan
        hypothesis must still beat ``cur`` by the margin; a network hypothesis must still fit within
        :func:`network_tolerance` of ``cur`` and at the level, and no accepted output (``votes``) may agree with the
        estimate."""
        p, h = self.params, self.pending
        moved = compose(h.pose, relative(h.odom, odom))
        jitter = np.array([p.confirm_jitter_m, p.confirm_jitter_m, p.confirm_jitter_rad])
        cloud = np.vstack([moved, moved + self.rng.normal(0.0, 1.0, (p.confirm_samples - 1, 3)) * jitter])
        cloud[:, 2] = wrap_angle(cloud[:, 2])
        f = fits(cloud)
        b = int(np.argmax(f))
        od = np.array(odom, dtype=np.float64)
        if f[b] > cur + p.margin:  # a network hypothesis the scan now prefers: a scan hypothesis from here
            self.pending = Hypothesis(cloud[b], od, 1 if h.by_network else h.confirmations + 1, h.why,
                                      turned=h.turned, source=h.source)
            return True
        if not h.by_network or f[b] < max(cur - network_tolerance(fits, cloud[b], ctx.est_pose), ctx.level):
            return False
        est_pose, est_cov = ctx.est_pose, ctx.est_cov
        vote = 0
        if votes:
            if h.turned:
                votes = half_turned(votes)
            if est_cov is not None and self._agrees(est_pose, est_cov, votes):
                return False  # the network is back on the estimate
            vote = int(self._agrees(cloud[b], self.hypothesis_cov(), votes))
        self.pending = Hypothesis(cloud[b], od, h.confirmations, h.why, h.votes + vote, True, h.turned)
        return True

    def _propose(self, fits, cur: float, odom, comps, why, flags, ctx: _Frame, votes, n: int | None = None) -> float:
        """Draw and refine ``n`` candidates (None: ``candidates``) around each component's pose (split over them),
        and with ``switch.half_turns`` as many around each component turned by half a turn (taken only where the
        scan prefers them by :data:`NETWORK_NATS`: the network's heading stands where the scan cannot tell); the
        refined hypothesis is compared with the estimate: better by the margin, a scan hypothesis; as good within
        :func:`network_tolerance`, at the level and away from the estimate (look-alike places, with
        ``network_confirmations`` > 0), a network hypothesis (a turned one is voted for by turned modes).
        Returns the (possibly refined) estimate fit."""
        p = self.params
        n = p.candidates if n is None else n
        est_pose, est_cov, level = ctx
        best, best_fit = self.best_of_components(comps, fits, n)
        turned = False
        if p.half_turns:
            t_best, t_fit = self.best_of_components(comps, fits, n, turned=True)
            if t_fit > best_fit + network_nats_fit(fits):
                best, best_fit, turned, why = t_best, t_fit, True, f"{why}; a mode turned by half a turn"
        if best is None:
            return cur
        if best_fit > cur + p.margin and p.refine_rounds > 0:
            near = self.jitter_free(np.tile(est_pose, (max(n // 4, MIN_DRAWS), 1)),
                                    np.array([p.estimate_jitter_m, p.estimate_jitter_m, p.estimate_jitter_rad]))
            cur = max(cur, self.best_candidate(np.vstack([est_pose, near]), fits, n)[1])
        od = np.array(odom, dtype=np.float64)
        if best_fit > cur + p.margin:
            self.pending = Hypothesis(best, od, 1, why, turned=turned)
        elif (p.network_confirmations > 0 and votes and est_cov is not None
              and best_fit >= max(cur - network_tolerance(fits, best, est_pose), level)
              and mahalanobis(best, self.hypothesis_cov(), est_pose, est_cov) > self.disagree_mahalanobis):
            self.pending = Hypothesis(best, od, 0, why, 0, True, turned)
        else:
            flags.append("network_hypothesis_rejected")
        return cur

    def best_of_components(self, comps, fits: Callable, n: int | None = None,
                           turned: bool = False) -> tuple[np.ndarray | None, float]:
        """Draw ``n`` (None: ``candidates``) poses (split over the components [(pose (3,), cov (3, 3), weight)]) in
        free space and refine each component's best (:meth:`best_candidate`); with ``turned``, around each component
        turned by half a turn (its position, its heading + π: ``switch.half_turns``). Returns (the best refined pose
        (3,), its scan fit), or (None, -inf) when no draw falls in free space."""
        p = self.params
        n = p.candidates if n is None else n
        share = n if len(comps) == 1 else max(n // len(comps), MIN_DRAWS)
        best, best_fit = None, -np.inf
        for mean, cov, _ in half_turned(comps) if turned else comps:
            cand = self.rng.multivariate_normal(mean, cov, size=share)
            cand[:, 2] = wrap_angle(cand[:, 2])
            cand = cand[self.free(cand[:, :2])]
            if len(cand):
                b, f = self.best_candidate(cand, fits, n)
                if f > best_fit:
                    best, best_fit = b, f
        return best, best_fit

    def jitter_free(self, centres: np.ndarray, std: np.ndarray) -> np.ndarray:
        """centres (M, 3) plus Gaussian noise of std (3,), heading wrapped; the draws in free space."""
        x = centres + self.rng.standard_normal(centres.shape) * std
        x[:, 2] = wrap_angle(x[:, 2])
        return x[self.free(x[:, :2])]

    def best_candidate(self, cand: np.ndarray, fits: Callable, n: int | None = None) -> tuple[np.ndarray, float]:
        """The best-fitting of candidate poses (N, 3), refined coarse to fine: each of ``refine_rounds``
        rounds draws ``n // 2`` poses (None: ``candidates // 2``) around the ``refine_keep`` best so far with the
        step halved (``refine_step_m`` / ``refine_step_rad`` first). Returns (pose (3,), its scan fit)."""
        p = self.params
        draws = max((p.candidates if n is None else n) // 2, MIN_DRAWS)
        f = fits(cand)
        step = np.array([p.refine_step_m, p.refine_step_m, p.refine_step_rad])
        for _ in range(p.refine_rounds):
            top = cand[np.argsort(f)[-p.refine_keep:]]
            new = self.jitter_free(top[self.rng.integers(0, len(top), draws)], step)
            if len(new):
                cand = np.vstack([top, new])
                f = np.concatenate([np.sort(f)[-p.refine_keep:], fits(new)])
            step = step / 2
        b = int(np.argmax(f))
        return cand[b], float(f[b])
