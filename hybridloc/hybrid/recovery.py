"""The switch check: a suspect estimate is replaced only by a network hypothesis that explains the scan
better (DESIGN.md 4.3), so a confidently wrong network output in a symmetric corridor does not throw
away a correct track.

When the lost detector says the estimate is suspect and an accepted network pose is at hand, candidate
poses are drawn from the network's distribution and refined coarse to fine on the scan; the estimate
is refined the same way (like with like: a correct but slightly offset estimate in clutter fits worse
than a refined look-alike elsewhere). If the best candidate beats the estimate by ``switch.margin``
(mean per-beam log-likelihood), it becomes a pending :class:`Hypothesis`, carried by odometry and
refined locally on each following frame until it has won ``switch.confirmations`` frames in a row.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from hybridloc.geometry import compose, relative, wrap_angle
from hybridloc.hybrid.params import SwitchParams

__all__ = ["Hypothesis", "Switch", "SwitchCheck", "MIN_DRAWS"]

#: Fewest poses a refinement round or the estimate's like-for-like refinement draws.
MIN_DRAWS = 10


@dataclass
class Hypothesis:
    """A network hypothesis under test.

    Attributes:
        pose: (3,) its refined pose (m, m, rad) at odometry ``odom``.
        odom: (3,) the odometry pose when it was last refined.
        confirmations: consecutive frames on which it explained the scan better than the estimate.
        why: what made the estimate suspect ('scan fit' or 'N disagreeing network poses').
    """

    pose: np.ndarray
    odom: np.ndarray
    confirmations: int
    why: str


@dataclass
class Switch:
    """A verified hypothesis: switch to ``hypothesis.pose``. ``fit`` is its scan fit, ``estimate_fit`` the
    (refined) estimate's fit it beat, both mean per-beam log-likelihoods."""

    hypothesis: Hypothesis
    fit: float
    estimate_fit: float


class SwitchCheck:
    """Proposes, confirms and verifies network hypotheses against the estimate.

    Args:
        params: :class:`~hybridloc.hybrid.params.SwitchParams`.
        free: ``free(xy (M, 2)) -> (M,) bool``, the map's free space.
        rng: the localizer's generator.
    """

    def __init__(self, params: SwitchParams, free: Callable, rng: np.random.Generator):
        self.params = params
        self.free = free
        self.rng = rng
        self.pending: Hypothesis | None = None

    def reset(self) -> None:
        """Drop the pending hypothesis (after a (re-)initialization)."""
        self.pending = None

    def check(self, fits: Callable, est_pose, est_fit: float, odom, comps=None,
              why: str | None = None, flags: list | None = None) -> Switch | None:
        """One frame of the check.

        Args:
            fits: ``fits(poses (M, 3)) -> (M,)`` scan fit of this frame's scan at poses.
            est_pose, est_fit: the estimate (3,) and its scan fit.
            odom: (3,) this frame's odometry.
            comps: the accepted network components [(pose (3,), cov (3, 3), weight)] (one for a one-mode
                network, one per accepted mode of a mixture) when the estimate is suspect (None: no new
                hypothesis is proposed this frame). Each component's hypothesis is refined on its own.
            why: what made the estimate suspect (for the reason text).
            flags: ``network_hypothesis_rejected`` is appended when a hypothesis loses.

        Returns:
            a :class:`Switch` when a hypothesis is verified, else None.
        """
        flags = [] if flags is None else flags
        cur = float(est_fit) if np.isfinite(est_fit) else -np.inf
        if self.pending is not None and not self._confirm(fits, cur, odom):
            self.pending = None
            flags.append("network_hypothesis_rejected")
        if self.pending is None and comps:
            cur = self._propose(fits, est_pose, cur, odom, comps, why, flags)
        if self.pending is not None and self.pending.confirmations >= self.params.confirmations:
            h, self.pending = self.pending, None
            return Switch(h, float(fits(h.pose[None])[0]), cur)
        return None

    def _confirm(self, fits, cur: float, odom) -> bool:
        """Carry the pending hypothesis by odometry, refine it locally; True if it still beats ``cur``."""
        p, h = self.params, self.pending
        moved = compose(h.pose, relative(h.odom, odom))
        jitter = np.array([p.confirm_jitter_m, p.confirm_jitter_m, p.confirm_jitter_rad])
        cloud = np.vstack([moved, moved + self.rng.normal(0.0, 1.0, (p.confirm_samples - 1, 3)) * jitter])
        cloud[:, 2] = wrap_angle(cloud[:, 2])
        f = fits(cloud)
        b = int(np.argmax(f))
        if f[b] > cur + p.margin:
            self.pending = Hypothesis(cloud[b], np.array(odom, dtype=np.float64), h.confirmations + 1, h.why)
            return True
        return False

    def _propose(self, fits, est_pose, cur: float, odom, comps, why, flags) -> float:
        """Draw and refine candidates around each component's pose (``candidates`` split over the components);
        the best refined hypothesis is compared with the estimate. Returns the (possibly refined) estimate fit."""
        p = self.params
        best, best_fit = self.best_of_components(comps, fits)
        if best is None:
            return cur
        if best_fit > cur + p.margin and p.refine_rounds > 0:
            near = self.jitter_free(np.tile(est_pose, (max(p.candidates // 4, MIN_DRAWS), 1)),
                                    np.array([p.estimate_jitter_m, p.estimate_jitter_m, p.estimate_jitter_rad]))
            cur = max(cur, self.best_candidate(np.vstack([est_pose, near]), fits)[1])
        if best_fit > cur + p.margin:
            self.pending = Hypothesis(best, np.array(odom, dtype=np.float64), 1, why)
        else:
            flags.append("network_hypothesis_rejected")
        return cur

    def best_of_components(self, comps, fits: Callable) -> tuple[np.ndarray | None, float]:
        """Draw ``candidates`` poses (split over the components [(pose (3,), cov (3, 3), weight)]) in free space
        and refine each component's best (:meth:`best_candidate`). Returns (the best refined pose (3,), its
        scan fit), or (None, -inf) when no draw falls in free space."""
        p = self.params
        share = p.candidates if len(comps) == 1 else max(p.candidates // len(comps), MIN_DRAWS)
        best, best_fit = None, -np.inf
        for mean, cov, _ in comps:
            cand = self.rng.multivariate_normal(mean, cov, size=share)
            cand[:, 2] = wrap_angle(cand[:, 2])
            cand = cand[self.free(cand[:, :2])]
            if len(cand):
                b, f = self.best_candidate(cand, fits)
                if f > best_fit:
                    best, best_fit = b, f
        return best, best_fit

    def jitter_free(self, centres: np.ndarray, std: np.ndarray) -> np.ndarray:
        """centres (M, 3) plus Gaussian noise of std (3,), heading wrapped; the draws in free space."""
        x = centres + self.rng.standard_normal(centres.shape) * std
        x[:, 2] = wrap_angle(x[:, 2])
        return x[self.free(x[:, :2])]

    def best_candidate(self, cand: np.ndarray, fits: Callable) -> tuple[np.ndarray, float]:
        """The best-fitting of candidate poses (N, 3), refined coarse to fine: each of ``refine_rounds``
        rounds draws ``candidates // 2`` poses around the ``refine_keep`` best so far with the step halved
        (``refine_step_m`` / ``refine_step_rad`` first). Returns (pose (3,), its scan fit)."""
        p = self.params
        f = fits(cand)
        step = np.array([p.refine_step_m, p.refine_step_m, p.refine_step_rad])
        for _ in range(p.refine_rounds):
            top = cand[np.argsort(f)[-p.refine_keep:]]
            new = self.jitter_free(top[self.rng.integers(0, len(top), max(p.candidates // 2, MIN_DRAWS))], step)
            if len(new):
                cand = np.vstack([top, new])
                f = np.concatenate([np.sort(f)[-p.refine_keep:], fits(new)])
            step = step / 2
        b = int(np.argmax(f))
        return cand[b], float(f[b])
