"""Places from the scan alone: the global scan search as a source of the switch check's hypotheses.

When the scan says the estimate may be wrong, the hybrid searches the whole map for the places where this
frame's scan fits best (:class:`~hybridloc.mcl.globalsearch.GlobalSearch`): on the first such frame, then every
``search.every`` frames while it lasts, never while a hypothesis is pending. The scan says so when its fit at the
estimate is below the lost detector's level, or when it *dropped*: more than ``switch.margin`` below the median fit
of the last ``search.window`` frames. The lost level alone is too low for real scans: after a kidnap on the Intel
log the estimate, 1.5-2.6 m off, fitted 0.13-0.43 per beam where the track had fitted 0.64, against a level of
-1.62. At the ground-truth poses of the three real logs' test parts the fit drops that way on 2.6-2.9 % of the
frames (window 50).

**Named places.** The scan *names* the best place when it beats the estimate's fit by ``switch.margin`` and every
other place the search found by the margin too: by the switch check's own standard, the scan cannot choose between
places closer than that. A named place enters the switch check as a *scan* hypothesis
(:meth:`~hybridloc.hybrid.recovery.SwitchCheck.propose_scan`): refined like the estimate, it must beat the
estimate's fit by the margin when proposed and again on each of the ``switch.confirmations`` frames that follow,
carried by odometry. It never opens a look-alike vote. In the hotel the best two places lay within 0.1 per beam of
each other on every one of 60 test scans (the truth first on 47 %), and proposing the best of them anyway raised
the hybrid's wrong switches from 19 to 45 in 500 kidnaps.

**Watched places.** Every other place the search found that fits better than the estimate is watched: carried by
odometry and refined on the scan each frame (:func:`~hybridloc.hybrid.held.carry_and_refine`, no draws), with the
estimate refined the same way, and its *evidence* against the estimate summed over the frames: the per-beam fit
difference, plus, on frames with an accepted network output, the network measurement's log-likelihood ratio between
the place and the estimate in the same currency (nats divided by ``fits.nats``, the nats of a fit difference of 1).
These are the two factors every particle is weighed by: a watched place is a particle the filter lost, and its
evidence is the log posterior ratio the filter would have given it. The particles go to the place with the most
evidence once it has ``search.evidence``, fits better than the estimate on that frame, and leads every other watched
place by ``search.evidence`` as well: look-alikes the scan cannot tell apart gather scan evidence together, and the
network's share decides between them (the heavy-tailed measurement bounds one frame's share). A place is dropped
when its evidence falls to ``-search.evidence``, when it fits below the lost level, after ``search.window`` frames,
or when the estimate reaches it. A re-initialization does not drop it:
its evidence goes on counting against the new estimate, so a place watched before a wrong switch can still win after
it (and one watched before a correct switch falls behind the corrected estimate). The margin
asks one frame to decide; where the scans of a building fit its map loosely (FR079, fits of 0.2-0.5 per beam at
the truth), a wrong estimate and the truth can differ by less than the margin on every frame (after one FR079
kidnap the truth fitted 0.31 against the estimate's 0.07 per beam, and 0.34 against 0.27 later), and only their
sum over the frames tells them apart.

The network and the search fail in different places. A network trained from the map alone offers the truth
after a kidnap on some kidnaps only (real logs: 14 to 15 of 24); the scan names the place on most frames where
the building is not repeated, and nowhere where it is.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from hybridloc.hybrid.held import carry_and_refine
from hybridloc.mcl.globalsearch import GlobalSearch, SearchParams, distinct, same_place

__all__ = ["PlaceSearch", "PlaceWin", "Watched", "names_place"]


def names_place(fits: np.ndarray, margin: float, est_fit: float = -np.inf) -> bool:
    """Whether the scan names the best of the search's places (``fits`` (M,), best first): it beats ``est_fit`` and
    every other place by ``margin`` (module docstring, "Named places")."""
    return len(fits) > 0 and fits[0] > est_fit + margin and (len(fits) == 1 or fits[0] > fits[1] + margin)


@dataclass
class Watched:
    """A searched place under watch: ``pose`` (3,) at odometry ``odom`` (3,), its evidence against the estimate
    (per-beam fit units) over ``frames`` frames: the summed fit differences plus the network's part ``network``."""

    pose: np.ndarray
    odom: np.ndarray
    evidence: float = 0.0
    frames: int = 0
    network: float = 0.0


class PlaceWin(NamedTuple):
    """A watched place that won: the particles go to ``pose`` (3,). ``fit`` / ``estimate_fit``: this frame's fits
    (mean per-beam log-likelihood); ``evidence``: the summed difference over ``frames`` frames, ``network`` of it
    from the network measurement."""

    pose: np.ndarray
    fit: float
    estimate_fit: float
    evidence: float
    frames: int
    network: float = 0.0

    def reason(self) -> str:
        """The re-initialization's reason text."""
        return (f"reinit: a place the scan search found won over the {self.frames} frames since (evidence "
                f"{self.evidence:.2f} per beam, the scan's {self.evidence - self.network:.2f}, the network's "
                f"{self.network:.2f}; fit now {self.fit:.2f} vs {self.estimate_fit:.2f})")


class PlaceSearch:
    """When to search and what to propose.

    Args:
        grid: the map; params: :class:`~hybridloc.mcl.globalsearch.SearchParams`.
    """

    def __init__(self, grid, params: SearchParams):
        self.grid, self.params = grid, params
        self._search: GlobalSearch | None = None
        self._suspect_frames = 0
        self._fits: deque = deque(maxlen=params.window)
        #: the places under watch (module docstring).
        self.watched: list[Watched] = []
        #: searches run since construction (for reports and tests).
        self.searches = 0

    def reset(self) -> None:
        """Forget the suspect run (after a (re-)initialization). The fits and the watched places are kept (module
        docstring): a re-initialization onto a wrong place must still compare with the fits of the track before it
        (FR079, a kidnap's wrong switch fitted 0.0-0.3 per beam for 80 frames against 0.46 before the kidnap, and a
        history started afresh at the re-initialization never saw a drop)."""
        self._suspect_frames = 0

    def dropped(self, fit: float, margin: float) -> bool:
        """Record this frame's estimate fit; True when it lies more than ``margin`` below the median of the previous
        ``window`` fits (False until ``window`` // 2 fits are recorded, and for a non-finite fit). With the search
        off nothing is recorded: with ``follow`` (nothing watched) and ``due`` (False), the step does no search work."""
        if not self.params.enabled:
            return False
        past = np.asarray(self._fits) if len(self._fits) >= max(self.params.window // 2, 1) else None
        if np.isfinite(fit):
            self._fits.append(float(fit))
        return past is not None and bool(np.isfinite(fit)) and fit < float(np.median(past)) - margin

    def due(self, suspect: bool) -> bool:
        """Count this frame; True on the first suspect frame of a run and every ``every`` frames after it."""
        if not (self.params.enabled and suspect):
            self._suspect_frames = 0
            return False
        self._suspect_frames += 1
        return (self._suspect_frames - 1) % self.params.every == 0

    def places(self, fits) -> tuple[np.ndarray, np.ndarray]:
        """The search's places (M, 3) and fits (M,) for this frame's scan (``fits``: a
        :class:`~hybridloc.mcl.likelihood.ScanFit`, whose field and end points the search uses)."""
        if self._search is None or self._search.field is not fits.field:
            self._search = GlobalSearch(self.grid, fits.field, self.params)
        self.searches += 1
        return self._search.places(fits.endpoints)

    def components(self, fits, est_fit: float, margin: float, cov: np.ndarray, odom=None) -> list:
        """Search: the place the scan names, as the switch check's components [(pose (3,), cov (3, 3), weight)]
        (``cov`` the spread its candidates are drawn with), or []. The scan names the best place when it beats
        ``est_fit`` by ``margin`` and every other place found by the margin too: by the switch check's own standard
        the scan cannot choose between places closer than that (look-alikes). The other places that fit better than
        ``est_fit`` are watched from odometry ``odom`` (3,) (None: not watched); a place within ``nms_m`` and
        ``nms_rad`` of one watched already is that one."""
        poses, f = self.places(fits)
        cur = float(est_fit) if np.isfinite(est_fit) else -np.inf
        p = self.params
        named = names_place(f, margin, cur)
        for q in poses[int(named):][f[int(named):] > cur] if odom is not None else ():
            if not any(same_place(q, w.pose, p.nms_m, p.nms_rad) for w in self.watched):
                self.watched.append(Watched(np.array(q), np.array(odom, dtype=np.float64)))
        return [(poses[0], cov, 1.0)] if named else []

    def follow(self, fits, est_pose, est_fit: float, odom, level: float, free, jitter,
               netll=None) -> PlaceWin | None:
        """One frame of the watched places (module docstring): each carried to ``odom`` (3,) and refined on ``fits``
        (``free(xy) -> bool``, lattice step ``jitter`` (3,)), against the estimate (``est_pose`` (3,), fit
        ``est_fit``) refined the same way; ``netll(poses (N, 3)) -> (N,)``: the log-likelihood of this frame's
        accepted network output (the filter's network measurement), None without one. Returns a :class:`PlaceWin`
        when the place with the most evidence has ``evidence``, fits better than the estimate on this frame, and
        leads every other watched place by ``evidence`` too (look-alikes the network cannot tell apart gather
        evidence together); else None."""
        if not self.watched or odom is None:
            return None
        p = self.params
        est = carry_and_refine(est_pose, odom, odom, fits, free, jitter)
        cur = float(est_fit) if np.isfinite(est_fit) else -np.inf
        est_at = est_pose if est is None or est[1] <= cur else est[0]
        cur = max(cur, -np.inf if est is None else est[1])
        alive = []
        for w in self.watched:
            best = carry_and_refine(w.pose, w.odom, odom, fits, free, jitter)
            if best is None or best[1] < level or same_place(best[0], est_pose, p.nms_m, p.nms_rad):
                continue  # into a wall, below the lost level, or the estimate is there now
            w.pose, w.odom = best[0], np.array(odom, dtype=np.float64)
            w.evidence += best[1] - cur
            w.frames += 1
            alive.append((w, best[1]))
        if netll is not None and alive:  # the network's nats in the scan's currency (per beam: fits.nats nats)
            ll = netll(np.vstack([est_at] + [w.pose for w, _ in alive]))
            for (w, _), lw in zip(alive, ll[1:]):
                d = float(lw - ll[0]) / fits.nats if np.isfinite(lw - ll[0]) else 0.0
                w.evidence, w.network = w.evidence + d, w.network + d
        alive.sort(key=lambda a: -a[0].evidence)  # two places refined into one are one: the more evidence stays
        alive = [alive[i] for i in distinct([w.pose for w, _ in alive], p.nms_m, p.nms_rad)]
        self.watched = [w for w, _ in alive if w.evidence > -p.evidence and w.frames < p.window]
        if not alive:
            return None
        (w, fw), rival = alive[0], alive[1][0].evidence if len(alive) > 1 else -np.inf
        if w.evidence >= p.evidence and fw > cur and w.evidence >= rival + p.evidence:
            return PlaceWin(w.pose, fw, cur, w.evidence, w.frames, w.network)
        return None

