"""The track held across a jump of the estimate: a jump the switch check did not make can be taken back.

The switch check (:mod:`~hybridloc.hybrid.recovery`) guards every re-initialization: a hypothesis must beat the
estimate's scan fit by ``switch.margin``. The filter itself can move the estimate without it. Particles the
mixture proposal draws at an accepted network mode, or the augmented MCL's uniform ones, outweigh the tracked
cluster on a few frames where a look-alike place explains the scan better, and the heaviest cluster, so the
estimate, is then somewhere else. If that place is wrong, nothing brings the estimate back while it still fits at
the lost detector's level, which is far below a correct track's fit.

Two cases on real logs (kidnap command of docs/map_training.md, the trial's own draws):

* FR079, trial 4. The robot turned on the spot at steps 30–34. A network mode 30 m away was accepted on 5 of 7
  frames, and the scan fitted it better there: 0.37 against 0.04 per beam for the best particle near the truth
  at step 34. The estimate jumped and stayed 30 m off for 60 steps with status ``tracking``. From step 45 on, the
  truth fitted better by 0.23 to 0.5 per beam (0.30 against 0.07, 0.31 against −0.21, ...).
* Intel, trial 2, steps 1251 and 1255. Uniform particles of the augmented MCL took over a cluster 0.25 m off
  the truth. The wrong place fitted 0.43 against 0.24 per beam, and the estimate stayed 9.7 m off for 12 steps
  until the lost detector fired.

So when the estimate moves farther than ``injection.agree_dist_m`` or turns by more than :data:`JUMP_RAD` from
the previous estimate carried by odometry, with no re-initialization, and the previous cloud was converged
(position spread within ``status.converged_std_m``), the previous track is **held**. On every following frame it
is carried by odometry and refined locally: the best of the carried pose and its 26 neighbours one
``switch.confirm_jitter_*`` step away (the jitter of a pending switch hypothesis). It wins, and the particles go
back to it, on a frame where it beats the estimate by ``switch.margin``; the estimate is refined like for like
first, as the switch check refines it (random draws from the localizer's generator, on such frames only). It is
dropped when its fit falls below the lost detector's level, when the estimate comes back to it (within the jump
test), or at any (re-)initialization. So a held track takes back only a jump the switch check would have refused;
a jump to a place that keeps explaining the scan better stands.
"""

from __future__ import annotations

import itertools
import math
from typing import NamedTuple

import numpy as np

from hybridloc.geometry import angle_diff, compose, relative, wrap_angle
from hybridloc.hybrid.recovery import MIN_DRAWS

__all__ = ["HeldTrack", "TakeBack", "JUMP_RAD", "carry_and_refine", "is_far_jump"]

#: The held track's local search each frame: the carried pose (row 0) and its 26 neighbours one
#: ``switch.confirm_jitter_*`` step away in x, y and heading. A lattice, not random draws: carrying a held track
#: takes nothing from the localizer's generator (only the like-for-like refinement of the estimate does, on a frame
#: where the held track beats the estimate's raw fit by the margin), so most runs draw what they drew without it.
_LATTICE = np.array(sorted(itertools.product((-1.0, 0.0, 1.0), repeat=3), key=lambda o: o != (0.0, 0.0, 0.0)))

#: A turn of the estimate by more than this (rad, 45°) between two steps, with no re-initialization, is a jump
#: (the heading test of the kidnap report's silent jumps, :func:`hybridloc.eval.replay.silent_jumps`).
JUMP_RAD = math.pi / 4


class TakeBack(NamedTuple):
    """A held track that won: the particles go back to ``pose`` (3,). ``fit`` is its scan fit, ``estimate_fit`` the
    refined estimate's it beat (mean per-beam log-likelihoods), ``steps`` the frames since the jump."""

    pose: np.ndarray
    fit: float
    estimate_fit: float
    steps: int

    def reason(self) -> str:
        """The re-initialization's reason text."""
        ago = f"{self.steps} frame{'' if self.steps == 1 else 's'} ago"
        return (f"reinit: back to the track the estimate left {ago} in a jump; it fits the scan better "
                f"({self.fit:.2f} vs {self.estimate_fit:.2f} per beam)")


def carry_and_refine(pose, odom_from, odom_to, fits, free, jitter) -> tuple[np.ndarray, float] | None:
    """``pose`` (3,) carried by odometry from ``odom_from`` to ``odom_to`` (3,) and refined on the scan (``fits``):
    the best-fitting of it and its 26 :data:`_LATTICE` neighbours ``jitter`` (3,) away that lie in free space
    (``free(xy) -> bool``). Returns (pose (3,), its fit), or None when none of them is free (carried into a wall)."""
    moved = compose(pose, relative(odom_from, odom_to))
    cloud = moved + _LATTICE * np.asarray(jitter, dtype=np.float64)
    cloud[:, 2] = wrap_angle(cloud[:, 2])
    cloud = cloud[free(cloud[:, :2])]
    if not len(cloud):
        return None
    f = fits(cloud)
    b = int(np.argmax(f))
    return cloud[b], float(f[b])


def is_far_jump(pose, carried, far_m: float) -> bool:
    """Whether ``pose`` (3,) lies farther than ``far_m`` (m) from ``carried`` (3,) or turned by more than
    :data:`JUMP_RAD` from it."""
    return (math.hypot(pose[0] - carried[0], pose[1] - carried[1]) > far_m
            or abs(angle_diff(pose[2], carried[2])) > JUMP_RAD)


class HeldTrack:
    """Holds the track the estimate left in a jump and takes the jump back where that track explains the scan
    better (module docstring).

    Args:
        switch: the localizer's :class:`~hybridloc.hybrid.recovery.SwitchCheck` (its parameters, generator and
            refinement: the held track is compared like for like, as a switch hypothesis).
        far_m: a move of the estimate farther than this (m) is a jump (the localizer passes
            ``injection.agree_dist_m``).
    """

    def __init__(self, switch, far_m: float):
        self.switch = switch
        self.far_m = float(far_m)
        self.pose: np.ndarray | None = None  # (3,) the held track's refined pose at odometry self.odom
        self.odom: np.ndarray | None = None
        self.steps = 0  # frames since the jump

    def reset(self) -> None:
        """Drop the held track (after a (re-)initialization)."""
        self.pose = self.odom = None
        self.steps = 0

    def observe(self, est_pose, carried, odom) -> None:
        """After a filter step with no re-initialization: hold ``carried`` (3,), the previous estimate carried by
        odometry to ``odom`` (3,), when the estimate ``est_pose`` (3,) jumped away from it and no track is held yet
        (the first track left is the one with a history; ``carried`` None: nothing to hold). A held track the
        estimate came back to is dropped."""
        if odom is None:
            return
        if self.pose is not None:
            moved = compose(self.pose, relative(self.odom, odom))
            if not is_far_jump(est_pose, moved, self.far_m):
                self.reset()
            return
        if carried is not None and is_far_jump(est_pose, carried, self.far_m):
            self.pose, self.odom, self.steps = np.array(carried, dtype=np.float64), np.array(odom, np.float64), 0

    def check(self, fits, est_pose, est_fit: float, odom, level: float) -> TakeBack | None:
        """One frame: carry the held track to ``odom`` (3,), refine it locally on the scan (``fits``, a
        :class:`~hybridloc.mcl.likelihood.ScanFit`) and compare it with the estimate (``est_pose`` (3,), its fit
        ``est_fit``). Returns a :class:`TakeBack` when it beats the estimate (refined like for like) by
        ``switch.margin``, else None; drops it when it fits below ``level`` (the lost detector's) or no pose of the
        local search lies in free space."""
        if self.pose is None or odom is None:
            return None
        sw, p = self.switch, self.switch.params
        self.steps += 1
        best = carry_and_refine(self.pose, self.odom, odom, fits, sw.free,
                                [p.confirm_jitter_m, p.confirm_jitter_m, p.confirm_jitter_rad])
        if best is None or best[1] < level:  # a track carried into a wall is no track
            self.reset()
            return None
        (self.pose, fb), self.odom = best, np.array(odom, dtype=np.float64)
        cur = float(est_fit) if np.isfinite(est_fit) else -np.inf
        if fb <= cur + p.margin:
            return None
        est = np.asarray(est_pose, dtype=np.float64)  # like for like: refined as the switch check refines it
        near = sw.jitter_free(np.tile(est, (max(p.candidates // 4, MIN_DRAWS), 1)),
                              np.array([p.estimate_jitter_m, p.estimate_jitter_m, p.estimate_jitter_rad]))
        cur = max(cur, sw.best_candidate(np.vstack([est, near]), fits)[1])
        if fb <= cur + p.margin:
            return None
        take = TakeBack(self.pose, fb, cur, self.steps)
        self.reset()
        return take
