"""Kümmerle relation files and the relation-based SLAM/localization metric.

File format (one relation per line, Kümmerle et al. 2009, the ``.relations`` files of the
"SLAM benchmark" data)::

    t1 t2 dx dy dz roll pitch yaw

the pose of the robot at time t2 expressed in its frame at time t1 (m, rad). Planar data use
``dx dy yaw``; dz, roll and pitch must be numbers and are ignored.

Metric (R. Kümmerle et al., "On measuring the accuracy of SLAM algorithms", Autonomous Robots
27(4):387–407, 2009, eq. 2): for each relation j with ground truth δ*_j and estimated
δ_j = ⊖x(t1) ⊕ x(t2), the error is ε_j = δ_j ⊖ δ*_j = ⊖δ*_j ⊕ δ_j; we report the translational
error ‖trans(ε_j)‖ (m) and rotational error |rot(ε_j)| (deg) as mean and standard deviation
(population, ddof = 0) over the relations whose two stamps could be looked up.

Pose lookup at t1 and t2: ``mode="nearest"`` takes the trajectory pose with the nearest stamp and
drops the relation if that stamp is more than ``tolerance_s`` away (the Intel relations' stamps
equal the ``/scan`` stamps to within 1 ms, so nearest with 5 ms selects exactly the relations
between scans of the trajectory); ``mode="interpolate"`` interpolates linearly between the two
bracketing poses (angle along the shorter arc) and drops the relation if the query is outside
the trajectory or the nearer bracketing stamp is more than ``tolerance_s`` away.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc.errors import InputError, LogFormatError
from hybridloc.formats.textrows import numeric_rows, read_text_file
from hybridloc.geometry import as_poses, pose_lerp, relative

__all__ = [
    "Relations", "RelationError", "read_relations", "write_relations", "lookup_poses", "relation_error",
    "relation_errors",
]


@dataclass
class Relations:
    """Relations: ``t1 (K,)``, ``t2 (K,)`` (s) and ``delta (K, 3)`` = (dx, dy, dyaw) of t2 in the frame at t1."""

    t1: np.ndarray
    t2: np.ndarray
    delta: np.ndarray
    path: Path | None = None

    def __len__(self) -> int:
        return int(self.t1.shape[0])

    def subset(self, mask) -> Relations:
        """The relations where ``mask`` (K,) is true."""
        m = np.asarray(mask, dtype=bool)
        return Relations(self.t1[m], self.t2[m], self.delta[m], self.path)


def read_relations(path) -> Relations:
    """Read a ``.relations`` file; LogFormatError naming ``path:line`` on a malformed line."""
    path, text = read_text_file(path, "relations file")
    a = numeric_rows(path, text, "t1 t2 dx dy dz roll pitch yaw")
    if not len(a):
        raise LogFormatError(f"{path}: no relations in file")
    return Relations(a[:, 0].copy(), a[:, 1].copy(), a[:, [2, 3, 7]].copy(), path)


def write_relations(path, rel: Relations) -> Path:
    """Write relations (dz = roll = pitch = 0) atomically."""
    from hybridloc.io_utils import atomic_write_text

    lines = [f"{a:.6f} {b:.6f} {d[0]:.6f} {d[1]:.6f} 0.000000 0.000000 0.000000 {d[2]:.6f}\n"
             for a, b, d in zip(rel.t1, rel.t2, rel.delta)]
    return atomic_write_text(path, "".join(lines))


def lookup_poses(stamps, poses, query, tolerance_s: float = 0.005, mode: str = "nearest"):
    """Trajectory poses at the query stamps.

    Args:
        stamps: (M,) trajectory stamps (s), sorted ascending (InputError otherwise).
        poses: (M, 3) trajectory poses.
        query: (K,) stamps to look up.
        tolerance_s: largest accepted distance to the nearest trajectory stamp.
        mode: ``"nearest"`` or ``"interpolate"`` (see the module docstring).

    Returns:
        ``(out (K, 3), ok (K,) bool)``; rows where ``ok`` is false are NaN.
    """
    t = np.asarray(stamps, dtype=np.float64).reshape(-1)
    p = as_poses(poses).reshape(-1, 3)
    q = np.asarray(query, dtype=np.float64).reshape(-1)
    if t.shape[0] != p.shape[0]:
        raise InputError(f"lookup_poses: {t.shape[0]} stamps but {p.shape[0]} poses")
    if mode not in ("nearest", "interpolate"):
        raise InputError(f"lookup_poses: mode must be 'nearest' or 'interpolate', got {mode!r}")
    out = np.full((q.shape[0], 3), np.nan)
    ok = np.zeros(q.shape[0], dtype=bool)
    if t.shape[0] == 0:
        return out, ok
    if np.any(np.diff(t) < 0):
        raise InputError("lookup_poses: trajectory stamps must be sorted ascending")
    j = np.searchsorted(t, q)  # t[j-1] <= q < t[j] roughly
    lo = np.clip(j - 1, 0, t.shape[0] - 1)
    hi = np.clip(j, 0, t.shape[0] - 1)
    dlo = np.abs(q - t[lo])
    dhi = np.abs(t[hi] - q)
    near = np.where(dlo <= dhi, lo, hi)
    dnear = np.minimum(dlo, dhi)
    ok = dnear <= tolerance_s
    if mode == "nearest":
        out[ok] = p[near[ok]]
        return out, ok
    inside = (q >= t[0]) & (q <= t[-1])
    ok &= inside
    span = t[hi] - t[lo]
    a = np.where(span > 0, (q - t[lo]) / np.where(span > 0, span, 1.0), 0.0)
    a = np.clip(a, 0.0, 1.0)
    res = pose_lerp(p[lo], p[hi], a)
    out[ok] = res[ok]
    return out, ok


@dataclass
class RelationError:
    """Kümmerle relation errors of one trajectory.

    Attributes:
        n: relations evaluated; n_total: relations in the file.
        trans_mean_m, trans_std_m: mean and std of ‖trans(ε)‖ (m).
        rot_mean_deg, rot_std_deg: mean and std of |rot(ε)| (deg).
        trans_errors_m (n,), rot_errors_deg (n,): per relation.
        used: (n_total,) bool, the relations evaluated.
    """

    n: int
    n_total: int
    trans_mean_m: float
    trans_std_m: float
    rot_mean_deg: float
    rot_std_deg: float
    trans_errors_m: np.ndarray
    rot_errors_deg: np.ndarray
    used: np.ndarray

    def summary(self) -> dict:
        """Plain-number summary (JSON-ready)."""
        return {k: getattr(self, k) for k in ("n", "n_total", "trans_mean_m", "trans_std_m", "rot_mean_deg",
                                              "rot_std_deg")}

    def __str__(self) -> str:
        return (f"{self.n}/{self.n_total} relations: translational {self.trans_mean_m:.4f} ± {self.trans_std_m:.4f} m, "
                f"rotational {self.rot_mean_deg:.3f} ± {self.rot_std_deg:.3f} deg")


def relation_errors(delta_est, delta_gt) -> tuple[np.ndarray, np.ndarray]:
    """Per-relation errors ε = ⊖δ* ⊕ δ: ``(trans (K,) m, rot (K,) rad ≥ 0)`` for (K, 3) relative poses."""
    e = relative(np.asarray(delta_gt, np.float64).reshape(-1, 3), np.asarray(delta_est, np.float64).reshape(-1, 3))
    return np.hypot(e[:, 0], e[:, 1]), np.abs(e[:, 2])


def relation_error(stamps, poses, relations: Relations, tolerance_s: float = 0.005,
                   mode: str = "nearest") -> RelationError:
    """Kümmerle relation error of the trajectory (stamps (M,), poses (M, 3)) on ``relations``.

    Relations whose t1 or t2 cannot be looked up (see :func:`lookup_poses`) are skipped; if none
    is left the means are NaN and ``n == 0`` (the caller decides whether that is an error).
    """
    a, oka = lookup_poses(stamps, poses, relations.t1, tolerance_s, mode)
    b, okb = lookup_poses(stamps, poses, relations.t2, tolerance_s, mode)
    used = oka & okb
    est = relative(a[used], b[used]) if used.any() else np.zeros((0, 3))
    tr, rot = relation_errors(est, relations.delta[used])
    rot_deg = np.rad2deg(rot)
    n = int(used.sum())

    def ms(x):
        return (float(np.mean(x)), float(np.std(x))) if x.size else (float("nan"), float("nan"))

    (tm, ts), (rm, rs) = ms(tr), ms(rot_deg)
    return RelationError(n, len(relations), tm, ts, rm, rs, tr, rot_deg, used)
