"""Global scan search: where on the whole map does this one scan fit best?

An exhaustive correlative search (Olson, "Real-time correlative scan matching", ICRA 2009, run over the map
instead of a window): every pose of a lattice over the map's free space (positions every ``step_m``,
``headings`` evenly spaced headings) is scored with the likelihood field the filter uses (sum of the used
beams' per-beam log-likelihoods, :class:`~hybridloc.mcl.likelihood.LikelihoodField`), the best lattice poses
are thinned to distinct places (non-maximum suppression), and each is aligned to the walls by the estimate's
Gauss–Newton refinement (:func:`~hybridloc.mcl.refine.refine_pose`) and scored again.

Why the hybrid needs it: on the real logs the network offers the truth after a kidnap only some of the time
(Intel 14 / 24, FR079 15 / 24), and the filter's uniform injection rarely lands within reach of the truth in a
building. One scan says much more: searched this way over the whole map (``hybridloc bench search``, 60 test
scans of each log, seed 1; docs/map_training.md), the best refined place lies within 1 m and 10° of the truth on
96.7 % (Intel), 100 % (ACES) and 81.7 % (FR079) of the scans, one of the five places on 96.7 / 100 / 90 %; in the
simulated hotel, whose rooms repeat, on 46.7 % (81.7 %). The search proposes; the hybrid decides
(:mod:`hybridloc.hybrid.search`): a place must beat the estimate's fit, and keep beating it as the robot moves.

Cost: P positions × ``headings`` × ``beams`` look-ups (Intel: 10,133 positions × 72 × 48 beams, 0.07 s a search on
this machine's two cores; ACES 16,479 positions 0.13 s, the office 23,573 positions 0.11 s). Above
``max_positions`` the lattice is coarsened so that no map costs more than that. Memory: one float32 score per
lattice pose (Intel 2.9 MB).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba as nb
import numpy as np

from hybridloc.errors import ConfigError
from hybridloc.geometry import angle_diff, wrap_angle
from hybridloc.grid import OccupancyGrid
from hybridloc.mcl.likelihood import LikelihoodField, beam_subset
from hybridloc.mcl.refine import refine_pose

__all__ = ["GlobalSearch", "SearchParams", "distinct", "lattice_scores", "lattice_scores_reference", "same_place"]


@dataclass
class SearchParams:
    """The global scan search (``hybrid.search``).

    Attributes:
        enabled: False = never search (the hybrid recovers from network outputs and the filter alone).
        step_m: spacing of the position lattice (m); headings: lattice headings per turn.
        clearance_m: lattice positions keep at least this distance from any obstacle (m): where a robot can stand.
        max_positions: a lattice with more positions is coarsened (its step grown) to about this many.
        places: distinct places kept and refined (the best ``places`` lattice poses at least ``nms_m`` or
            ``nms_rad`` apart).
        nms_m / nms_rad: two lattice poses closer than both are the same place (m, rad).
        every: while the scan keeps saying the estimate may be wrong, search again after this many frames (the
            first such frame searches; :mod:`hybridloc.hybrid.search`).
        window: the fit at the estimate has dropped when it lies ``switch.margin`` below the median of this many
            previous frames' fits.
        evidence: a watched place (:mod:`hybridloc.hybrid.search`) wins once its per-beam fit, less the estimate's,
            summed over the frames since it was found, reaches this, it still fits better, and it leads every other
            watched place by this too; it is dropped at minus this. 1.0: above the 0.6 the switch check's margin
            rule asks of a hypothesis in all (0.3 on each of its 2 frames), since the watched places are the best
            of many the search scored.
        beams: the lattice is scored with this many of the scan's used beams, spread evenly (all of them align
            and score the places).
        refine_iterations: Gauss–Newton steps of each place's alignment.
    """

    enabled: bool = True
    step_m: float = 0.2
    headings: int = 72
    clearance_m: float = 0.2
    max_positions: int = 40_000
    places: int = 5
    nms_m: float = 1.0
    nms_rad: float = 0.5
    every: int = 10
    window: int = 50
    evidence: float = 1.0
    beams: int = 48
    refine_iterations: int = 10

    def __post_init__(self):
        for name in ("step_m", "nms_m", "nms_rad"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ConfigError(f"hybrid.search.{name}: must be finite and > 0, got {v}")
        for name in ("headings", "max_positions", "places", "every", "window", "beams"):
            v = getattr(self, name)
            if not (isinstance(v, int) and not isinstance(v, bool) and v >= 1):
                raise ConfigError(f"hybrid.search.{name}: must be an integer >= 1, got {v!r}")
        if not (math.isfinite(self.evidence) and self.evidence > 0):
            raise ConfigError(f"hybrid.search.evidence: must be finite and > 0, got {self.evidence}")
        if not (math.isfinite(self.clearance_m) and self.clearance_m >= 0):
            raise ConfigError(f"hybrid.search.clearance_m: must be finite and >= 0, got {self.clearance_m}")
        v = self.refine_iterations
        if not (isinstance(v, int) and not isinstance(v, bool) and v >= 0):
            raise ConfigError(f"hybrid.search.refine_iterations: must be an integer >= 0, got {v!r}")


def same_place(a, b, dist_m: float, ang_rad: float) -> bool:
    """Whether poses a and b (3,) lie within ``dist_m`` (m) and ``ang_rad`` (rad) of each other: one place to the
    search (``nms_m``, ``nms_rad``)."""
    return math.hypot(a[0] - b[0], a[1] - b[1]) < dist_m and abs(angle_diff(a[2], b[2])) < ang_rad


def distinct(poses, dist_m: float, ang_rad: float, limit: int = 0) -> np.ndarray:
    """Greedy non-maximum suppression of poses (N, 3), best first: the indices (int64) of those that are not
    :func:`same_place` as any one kept before, at most ``limit`` of them (0: no limit)."""
    kept: list[int] = []
    for i, q in enumerate(poses):
        if not any(same_place(q, poses[k], dist_m, ang_rad) for k in kept):
            kept.append(i)
            if len(kept) == limit:
                break
    return np.array(kept, dtype=np.int64)


@nb.njit(cache=True, parallel=True, boundscheck=False)
def lattice_scores(cx, cy, dx, dy, flat, w1, h1):
    """Scores (T, P) float32: for heading t and position p, the sum over beams k of the padded field at column
    cx[p] + dx[t, k], row cy[p] + dy[t, k] (the pad's corner, the off-map value, where that lies off the grid).

    Lattice positions are cell centres, so a beam's cell splits into the position's cell and an offset that depends
    only on the heading: floor(ix + 0.5 + u) = ix + floor(0.5 + u). Heading by heading, the positions (in row-major
    order) then read the field nearly in sequence.

    Args:
        cx, cy: (P,) int64 the positions' cells in the padded grid (map cell + 1).
        dx, dy: (T, K) int64 the beams' cell offsets at each heading.
        flat: the padded per-cell field, raveled ((H + 1) (W + 1),); cell 0 holds the off-map value.
        w1, h1: the padded grid's width and height.
    """
    nt, nk = dx.shape
    npos = cx.shape[0]
    out = np.zeros((nt, npos), np.float32)
    off = np.float32(flat[0])
    for t in nb.prange(nt):
        row = out[t]
        for k in range(nk):
            ox, oy = dx[t, k], dy[t, k]
            for p in range(npos):
                x, y = cx[p] + ox, cy[p] + oy
                if 0 <= x < w1 and 0 <= y < h1:
                    row[p] += np.float32(flat[y * w1 + x])
                else:
                    row[p] += off
    return out


def lattice_scores_reference(cx, cy, dx, dy, flat, w1, h1) -> np.ndarray:
    """NumPy twin of :func:`lattice_scores` (for tests)."""
    x = cx[None, :, None] + dx[:, None, :]
    y = cy[None, :, None] + dy[:, None, :]
    ok = (x >= 0) & (x < w1) & (y >= 0) & (y < h1)
    v = np.where(ok, flat[np.where(ok, y * w1 + x, 0)], flat[0]).astype(np.float32)
    out = np.zeros(v.shape[:2], np.float32)
    for k in range(v.shape[2]):  # the compiled kernel's order of summation
        out += v[:, :, k]
    return out


class GlobalSearch:
    """The lattice over one map and likelihood field, built once; :meth:`places` per scan.

    Args:
        grid: the map; field: the likelihood field the filter weighs scans with (its per-cell values and its
            used beams are the search's); params: :class:`SearchParams`.
    """

    def __init__(self, grid: OccupancyGrid, field: LikelihoodField, params: SearchParams | None = None):
        self.grid, self.field = grid, field
        self.params = p = params or SearchParams()
        cells = grid.free_cell_index(p.clearance_m)
        w = grid.width
        iy, ix = cells // w, cells % w
        k = max(1, int(round(p.step_m / grid.resolution)))
        if cells.size / k**2 > p.max_positions:
            k = int(math.ceil(math.sqrt(cells.size / p.max_positions)))
        keep = (iy % k == 0) & (ix % k == 0)
        #: (P, 2) the lattice positions (cell centres, m) and the lattice step actually used (m).
        self.positions = grid.cell_to_world(np.column_stack([ix[keep], iy[keep]]))
        self.step_m = k * grid.resolution
        self.headings = wrap_angle(np.arange(p.headings) * (2.0 * math.pi / p.headings))
        self._cx = (ix[keep] + 1).astype(np.int64)  # the padded grid's column and row
        self._cy = (iy[keep] + 1).astype(np.int64)

    def scores(self, endpoints_m: np.ndarray, reference: bool = False) -> np.ndarray:
        """Mean per-beam log-likelihood (T, P) of the used end points (K, 2) (robot frame, m) at every lattice
        pose (heading t, position p). ``reference``: the NumPy twin."""
        e = np.asarray(endpoints_m, dtype=np.float64).reshape(-1, 2)
        f = self.field
        c, s = np.cos(self.headings)[:, None], np.sin(self.headings)[:, None]
        inv = 1.0 / self.grid.resolution
        dx = np.floor(0.5 + (c * e[:, 0] - s * e[:, 1]) * inv).astype(np.int64)
        dy = np.floor(0.5 + (s * e[:, 0] + c * e[:, 1]) * inv).astype(np.int64)
        padded = f.padded
        flat = padded.ravel()
        kern = lattice_scores_reference if reference else lattice_scores
        raw = kern(self._cx, self._cy, dx, dy, flat, padded.shape[1], padded.shape[0]).astype(np.float64)
        if f.llf is None:  # coded storage: value = off_map + code * step
            raw = e.shape[0] * f.off_map_log_lik + raw * f.code_step
        return raw / max(e.shape[0], 1)

    def places(self, endpoints_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The ``places`` best distinct places for the end points (K, 2): (poses (M, 3), fits (M,)), M <= places,
        best first; each refined on the walls and scored by the field (mean per-beam log-likelihood). M = 0 for a
        scan without end points or a map without lattice positions."""
        p = self.params
        e = np.asarray(endpoints_m, dtype=np.float64).reshape(-1, 2)
        if e.shape[0] == 0 or self.positions.shape[0] == 0:
            return np.empty((0, 3)), np.empty(0)
        sc = self.scores(e[beam_subset(e.shape[0], p.beams)])
        flat = sc.ravel()
        m = min(flat.size, 64 * p.places)
        top = np.argpartition(-flat, m - 1)[:m]
        top = top[np.argsort(-flat[top], kind="stable")]
        t, pos = np.divmod(top, sc.shape[1])
        cand = np.column_stack([self.positions[pos], self.headings[t]])
        kept = cand[self._distinct(cand)]
        g, lp = self.grid, self.field.params
        dist = g.distance_field()
        ref = np.array([refine_pose(q, e, dist, g.origin, g.resolution, lp.sigma_hit_m, lp.max_distance_m,
                                    p.refine_iterations) for q in kept])
        fits = self.field.mean_log_likelihood_endpoints(ref, e)
        order = np.argsort(-fits, kind="stable")
        ref, fits = ref[order], fits[order]
        keep = self._distinct(ref)  # two places refined into one basin are one place
        return ref[keep], fits[keep]

    def _distinct(self, poses: np.ndarray) -> np.ndarray:
        """The indices of the first ``places`` distinct poses of (N, 3), best first (:func:`distinct`)."""
        p = self.params
        return distinct(poses, p.nms_m, p.nms_rad, p.places)
