"""A pose graph over the stamps of a ``.relations`` file: nodes, odometry edges, relation edges.

Nodes are the scans whose stamps the relations name (each relation stamp matched to the nearest
scan within a tolerance; stamps that match the same scan share one node). Edges, all SE(2)
"between" measurements z of the pose of node j in the frame of node i:

* odometry edges between consecutive nodes, z = ⊖o_i ⊕ o_j (raw odometry at the two scans), with
  the distance ``dist_m`` and rotation ``rot_rad`` the odometry travelled from i to j (summed over
  the scans in between) for the noise model; an edge exists only where odometry messages cover
  the interval without a gap longer than ``max_odom_gap_s``;
* relation edges, z = (dx, dy, dyaw) of the relation (loop closures hundreds of seconds apart included).

:func:`build_graph` makes it (arrays in, arrays out) and refuses a graph with a part that neither
a relation nor odometry ties to the rest, naming the stamps cut off (Kümmerle et al. 2009 for the
relations; Grisetti et al., "A tutorial on graph-based SLAM", 2010, for the graph).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hybridloc.errors import LogFormatError
from hybridloc.formats.relations import Relations
from hybridloc.geometry import as_poses, relative

__all__ = ["ODOM", "RELATION", "PoseGraph", "match_stamps", "odometry_travel", "build_graph", "components"]

#: Edge kinds.
ODOM, RELATION = 0, 1


@dataclass
class PoseGraph:
    """A planar pose graph.

    Attributes:
        stamps: (N,) node stamps (s, the matched scans' stamps), ascending.
        scan_idx: (N,) index of each node's scan in the log, strictly increasing.
        odom: (N, 3) raw odometry pose at each node.
        i, j: (E,) node indices of each edge (measurement of node j in the frame of node i).
        z: (E, 3) measurements (dx, dy, dyaw) (m, m, rad).
        kind: (E,) :data:`ODOM` or :data:`RELATION`.
        rel_idx: (E,) index of a relation edge in the relations file (-1 for odometry edges).
        dist_m, rot_rad: (E,) distance and absolute rotation travelled by odometry from i to j
            (for relation edges, along the odometry between their two nodes).
        meta: counts of what was dropped while building (for the sequence header).
    """

    stamps: np.ndarray
    scan_idx: np.ndarray
    odom: np.ndarray
    i: np.ndarray
    j: np.ndarray
    z: np.ndarray
    kind: np.ndarray
    rel_idx: np.ndarray
    dist_m: np.ndarray
    rot_rad: np.ndarray
    meta: dict = field(default_factory=dict)

    @property
    def num_nodes(self) -> int:
        return int(self.stamps.shape[0])

    @property
    def num_edges(self) -> int:
        return int(self.i.shape[0])

    def subgraph(self, keep) -> PoseGraph:
        """The same nodes with only the edges where ``keep`` (E,) is true."""
        k = np.asarray(keep, dtype=bool)
        return PoseGraph(self.stamps, self.scan_idx, self.odom, self.i[k], self.j[k], self.z[k], self.kind[k],
                         self.rel_idx[k], self.dist_m[k], self.rot_rad[k], dict(self.meta))


def match_stamps(scan_stamps, query, tolerance_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Nearest scan to each query stamp: ``(index (K,) int64, ok (K,) bool)`` (ok: within ``tolerance_s``)."""
    t = np.asarray(scan_stamps, dtype=np.float64).reshape(-1)
    q = np.asarray(query, dtype=np.float64).reshape(-1)
    if t.size == 0:
        return np.zeros(q.shape[0], np.int64), np.zeros(q.shape[0], bool)
    hi = np.clip(np.searchsorted(t, q), 0, t.size - 1)
    lo = np.clip(hi - 1, 0, t.size - 1)
    near = np.where(np.abs(q - t[lo]) <= np.abs(t[hi] - q), lo, hi)
    return near.astype(np.int64), np.abs(t[near] - q) <= tolerance_s


def odometry_travel(odom) -> tuple[np.ndarray, np.ndarray]:
    """Cumulative distance (N,) (m) and absolute rotation (N,) (rad) along odometry poses (N, 3)."""
    o = as_poses(odom).reshape(-1, 3)
    d = relative(o[:-1], o[1:]) if o.shape[0] > 1 else np.zeros((0, 3))
    return (np.concatenate([[0.0], np.cumsum(np.hypot(d[:, 0], d[:, 1]))]),
            np.concatenate([[0.0], np.cumsum(np.abs(d[:, 2]))]))


def _odom_covered(odom_stamps, t0: np.ndarray, t1: np.ndarray, max_gap_s: float) -> np.ndarray:
    """(E,) bool: odometry messages cover each [t0, t1] with no gap longer than ``max_gap_s``."""
    ts = np.asarray(odom_stamps, dtype=np.float64).reshape(-1)
    if ts.size == 0:
        return np.zeros(t0.shape[0], bool)
    gaps = np.diff(ts)
    # running maximum of gaps via a sparse table is overkill: intervals are between consecutive nodes
    a = np.searchsorted(ts, t0, side="right") - 1  # last message at or before t0
    b = np.searchsorted(ts, t1, side="left")  # first message at or after t1
    ok = (a >= 0) & (b < ts.size)
    out = np.zeros(t0.shape[0], bool)
    for e in np.nonzero(ok)[0]:
        out[e] = gaps[a[e]:b[e]].max(initial=0.0) <= max_gap_s
    return out


def components(num_nodes: int, i, j) -> np.ndarray:
    """Connected-component label (N,) of each node of an undirected graph with edges (i, j)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    g = coo_matrix((np.ones(len(i)), (np.asarray(i), np.asarray(j))), shape=(num_nodes, num_nodes))
    return connected_components(g, directed=False)[1]


def _stamp_list(t: np.ndarray, first: int = 6) -> str:
    s = ", ".join(f"{v:.3f}" for v in t[:first])
    return s + (f", ... ({t.size} in all)" if t.size > first else "")


def build_graph(scan_stamps, odom, odom_stamps, relations: Relations, tolerance_s: float = 0.001,
                max_odom_gap_s: float = 5.0, where: str = "relations") -> PoseGraph:
    """The pose graph of ``relations`` over a log's scans (see the module docstring).

    Args:
        scan_stamps: (S,) scan stamps (s), ascending.
        odom: (S, 3) raw odometry pose at each scan (e.g. :func:`hybridloc.geometry.poses_at`).
        odom_stamps: (M,) stamps of the odometry messages (s), to find gaps in the odometry.
        relations: the relations (t1, t2, delta).
        tolerance_s: a relation stamp matches the nearest scan within this (s).
        max_odom_gap_s: no odometry edge across a gap between odometry messages longer than this (s).
        where: names the input files in errors (e.g. "REL (with BAG)").

    Raises:
        LogFormatError naming ``where`` if no relation has both stamps matched to scans, or if the
        graph falls apart (a part tied to the rest by no relation and no odometry edge: its stamps
        are listed).
    """
    st = np.asarray(scan_stamps, dtype=np.float64).reshape(-1)
    o = as_poses(odom).reshape(-1, 3)
    k1, ok1 = match_stamps(st, relations.t1, tolerance_s)
    k2, ok2 = match_stamps(st, relations.t2, tolerance_s)
    ok = ok1 & ok2
    if not ok.any():
        span = f"{relations.t1.min():.3f} .. {relations.t2.max():.3f}" if len(relations) else "none"
        scans = f"{st[0]:.3f} .. {st[-1]:.3f}" if st.size else "no scans"
        raise LogFormatError(f"{where}: none of the {len(relations)} relations has both stamps within "
                             f"{tolerance_s * 1e3:g} ms of a scan (relation stamps {span}, scans {scans})")
    same = ok & (k1 == k2)
    use = ok & ~same
    scan_idx = np.unique(np.concatenate([k1[use], k2[use]]))
    node_of = {int(s): n for n, s in enumerate(scan_idx)}
    ri = np.array([node_of[int(s)] for s in k1[use]], np.int64)
    rj = np.array([node_of[int(s)] for s in k2[use]], np.int64)
    cum_d, cum_r = odometry_travel(o)
    on = o[scan_idx]
    n = scan_idx.shape[0]
    oi = np.arange(n - 1)
    covered = _odom_covered(odom_stamps, st[scan_idx[:-1]], st[scan_idx[1:]], max_odom_gap_s)
    oi = oi[covered]
    i = np.concatenate([oi, ri])
    j = np.concatenate([oi + 1, rj])
    z = np.concatenate([relative(on[oi], on[oi + 1]).reshape(-1, 3), relations.delta[use]])
    kind = np.concatenate([np.full(oi.size, ODOM), np.full(ri.size, RELATION)]).astype(np.int8)
    rel_idx = np.concatenate([np.full(oi.size, -1), np.nonzero(use)[0]]).astype(np.int64)
    si, sj = scan_idx[np.minimum(i, j)], scan_idx[np.maximum(i, j)]
    g = PoseGraph(st[scan_idx], scan_idx, on, i, j, z, kind, rel_idx, cum_d[sj] - cum_d[si], cum_r[sj] - cum_r[si])
    g.meta = {"relations": int(len(relations)), "relations_used": int(use.sum()),
              "relations_unmatched": int((~ok).sum()), "relations_same_scan": int(same.sum()),
              "nodes": int(n), "odometry_edges": int(oi.size),
              "odometry_gaps_cut": int(n - 1 - oi.size), "tolerance_s": float(tolerance_s),
              "max_odom_gap_s": float(max_odom_gap_s)}
    _check_connected(g, where)
    return g


def _check_connected(g: PoseGraph, where: str) -> None:
    lab = components(g.num_nodes, g.i, g.j)
    sizes = np.bincount(lab)
    if sizes.size == 1:
        return
    main = int(np.argmax(sizes))
    cut = g.stamps[lab != main]
    raise LogFormatError(
        f"{where}: the pose graph falls apart into {sizes.size} parts: {cut.size} of {g.num_nodes} relation "
        f"stamps are tied to the rest by no relation and no odometry (gap in the odometry longer than "
        f"{g.meta['max_odom_gap_s']:g} s): {_stamp_list(cut)}")
