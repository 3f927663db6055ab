"""Ground truth for every scan of a raw log from a few corrected key frames (the real-data join).

A raw log has many scans with raw odometry; a corrected log (e.g. gmapping's) has a few of the same
scans with corrected poses but other stamps. This module joins them, format-free (arrays in, arrays out):

1. :func:`match_scans` finds, for each corrected scan, the one raw scan with identical ranges
   (compared after rounding to the log's 0.01 m precision): that gives each corrected pose its
   ipc stamp and its raw odometry.
2. :func:`clean_odometry` drops out-of-order odometry messages (optional); the odometry at the scan
   stamps is :func:`hybridloc.geometry.poses_at`.
3. :func:`dense_ground_truth` gives every raw scan a ground-truth pose by following the raw
   odometry from the previous corrected key frame and distributing the correction that the next
   key frame reveals along the way (see its docstring).
4. :func:`keyframe_holdout_error` measures the interpolation error on key frames that were left out.

:mod:`hybridloc.datasets.intel` applies it to the Intel Research Lab bag and corrected log.
"""

from __future__ import annotations

import numpy as np

from hybridloc.errors import InputError, LogFormatError
from hybridloc.geometry import as_poses, compose, relative, wrap_angle

__all__ = [
    "match_scans",
    "clean_odometry",
    "dense_ground_truth",
    "keyframe_holdout_error",
    "DEFAULT_ROT_WEIGHT_M_PER_RAD",
]

#: Weight of rotation against translation when distributing a correction along the path (m per rad).
DEFAULT_ROT_WEIGHT_M_PER_RAD = 0.5


def match_scans(key_ranges, raw_ranges, decimals: int = 2, no_return_m: float | None = 81.83) -> np.ndarray:
    """Index of the raw scan whose ranges equal each key scan's ranges.

    Args:
        key_ranges: (K, B) ranges of the key (e.g. corrected) scans (m).
        raw_ranges: (N, B) ranges of all raw scans (m).
        decimals: ranges are compared after rounding to this many decimals (CARMEN logs print 0.01 m).
        no_return_m: ranges at or above this (and non-finite ones) compare equal to each other
            (None: compare them as they are).

    Returns:
        (K,) int64 indices into raw_ranges.

    Raises:
        LogFormatError if a key scan matches no raw scan, or several raw scans that differ in
        nothing (ambiguous), naming the key scan indices.
    """
    kr = np.asarray(key_ranges, dtype=np.float64)
    rr = np.asarray(raw_ranges, dtype=np.float64)
    if kr.ndim != 2 or rr.ndim != 2 or kr.shape[1] != rr.shape[1]:
        raise InputError(f"match_scans: expected (K, B) and (N, B) ranges with the same B, got {kr.shape}, {rr.shape}")

    def canon(a):
        a = np.round(a, decimals)
        bad = ~np.isfinite(a)
        if no_return_m is not None:
            bad |= a >= no_return_m
        a[bad] = -1.0
        return a + 0.0  # -0.0 -> 0.0

    table: dict[bytes, list[int]] = {}
    for i, row in enumerate(canon(rr)):
        table.setdefault(row.tobytes(), []).append(i)
    out = np.empty(kr.shape[0], dtype=np.int64)
    missing, ambiguous = [], []
    for k, row in enumerate(canon(kr)):
        hits = table.get(row.tobytes(), [])
        if len(hits) == 1:
            out[k] = hits[0]
        elif not hits:
            missing.append(k)
        else:
            ambiguous.append(k)
    if missing or ambiguous:
        raise LogFormatError(
            f"match_scans: {len(missing)} key scan(s) match no raw scan (first: {missing[:5]}), "
            f"{len(ambiguous)} match several (first: {ambiguous[:5]})"
        )
    return out


def clean_odometry(stamps, poses, spike_m: float = 0.1, max_rounds: int = 5) -> tuple[np.ndarray, np.ndarray]:
    """Drop out-of-order odometry messages: ``(stamps (M',), poses (M', 3))``.

    The Intel bag's ``/odom`` carries receive (ipc) stamps that arrive in bursts, so about 1 % of
    the messages sit out of order: the pose jumps back by decimetres and forward again. A message
    k is such a spike if the path through it is longer than the direct step from k-1 to k+1 by
    more than ``spike_m`` (m); spikes are removed (repeatedly, up to ``max_rounds``).
    """
    t = np.asarray(stamps, dtype=np.float64).reshape(-1)
    p = as_poses(poses).reshape(-1, 3)
    keep = np.ones(t.shape[0], dtype=bool)
    for _ in range(max_rounds):
        idx = np.nonzero(keep)[0]
        if idx.size < 3:
            break
        q = p[idx]
        a, c, ac = relative(q[:-2], q[1:-1]), relative(q[1:-1], q[2:]), relative(q[:-2], q[2:])
        detour = np.hypot(a[:, 0], a[:, 1]) + np.hypot(c[:, 0], c[:, 1]) - np.hypot(ac[:, 0], ac[:, 1])
        spikes = np.nonzero(detour > spike_m)[0] + 1
        if spikes.size == 0:
            break
        keep[idx[spikes]] = False
    return t[keep], p[keep]


def _path_param(odom: np.ndarray, rot_weight: float) -> np.ndarray:
    """Cumulative motion s (N,) along odometry poses: Σ (‖Δxy‖ + w·|Δθ|)."""
    d = relative(odom[:-1], odom[1:]) if odom.shape[0] > 1 else np.zeros((0, 3))
    step = np.hypot(d[:, 0], d[:, 1]) + rot_weight * np.abs(d[:, 2])
    return np.concatenate([[0.0], np.cumsum(step)])


def dense_ground_truth(key_idx, key_poses, odom, stamps=None,
                       rot_weight_m_per_rad: float = DEFAULT_ROT_WEIGHT_M_PER_RAD) -> tuple[np.ndarray, np.ndarray]:
    """Ground truth for every scan from corrected key frames and raw odometry.

    For scans i between consecutive key frames a < b (scan indices) with corrected poses A, B and
    odometry poses o_a, o_i, o_b:

    * dead reckoning from A: P_i = A ⊕ (⊖o_a ⊕ o_i), so P_a = A;
    * the correction the next key frame reveals, in the frame of the predicted P_b:
      D = ⊖P_b ⊕ B (small: what odometry got wrong over the gap);
    * distribute it along the path: gt_i = P_i ⊕ (s_i · D), with s_i ∈ [0, 1] the fraction of the
      motion from a to i (translation + ``rot_weight_m_per_rad`` × rotation along the odometry;
      the time fraction when the robot did not move, if ``stamps`` are given, else 0). Scaling
      D = (dx, dy, dθ) componentwise is exact at both ends (gt_a = A, gt_b = B) and a
      first-order interpolation in between.

    Scans before the first / after the last key frame follow odometry from that key frame.

    Args:
        key_idx: (K,) indices of the key scans among the N scans, strictly increasing.
        key_poses: (K, 3) corrected poses of the key scans.
        odom: (N, 3) raw odometry pose at every scan.
        stamps: (N,) scan stamps (s), used only where the odometry shows no motion.
        rot_weight_m_per_rad: weight of rotation in the motion fraction.

    Returns:
        ``(gt (N, 3), inside (N,) bool)``; ``inside`` is false for the extrapolated scans before
        the first and after the last key frame.
    """
    ki = np.asarray(key_idx, dtype=np.int64).reshape(-1)
    kp = as_poses(key_poses).reshape(-1, 3)
    o = as_poses(odom).reshape(-1, 3)
    n = o.shape[0]
    if ki.shape[0] != kp.shape[0] or ki.shape[0] == 0:
        raise InputError(f"dense_ground_truth: {ki.shape[0]} key indices but {kp.shape[0]} key poses")
    if np.any(np.diff(ki) <= 0) or ki[0] < 0 or ki[-1] >= n:
        raise InputError("dense_ground_truth: key_idx must be strictly increasing indices into the scans")
    s_all = _path_param(o, rot_weight_m_per_rad)
    t_all = None if stamps is None else np.asarray(stamps, dtype=np.float64).reshape(-1)
    gt = np.empty((n, 3))
    inside = np.zeros(n, dtype=bool)
    # before the first / after the last key frame: odometry from that key frame
    gt[: ki[0] + 1] = compose(kp[0], relative(o[ki[0]], o[: ki[0] + 1]))
    gt[ki[-1]:] = compose(kp[-1], relative(o[ki[-1]], o[ki[-1]:]))
    for k in range(ki.shape[0] - 1):
        a, b = ki[k], ki[k + 1]
        seg = slice(a, b + 1)
        P = compose(kp[k], relative(o[a], o[seg]))  # (m, 3)
        D = relative(P[-1], kp[k + 1])
        ds = s_all[b] - s_all[a]
        if ds > 1e-9:
            frac = (s_all[seg] - s_all[a]) / ds
        elif t_all is not None and t_all[b] > t_all[a]:
            frac = (t_all[seg] - t_all[a]) / (t_all[b] - t_all[a])
        else:
            frac = np.zeros(b - a + 1)
        frac[-1] = 1.0
        gt[seg] = compose(P, frac[:, None] * D[None, :])
        inside[seg] = True
    gt[:, 2] = wrap_angle(gt[:, 2])
    return gt, inside


def keyframe_holdout_error(key_idx, key_poses, odom, stamps=None, every: int = 2,
                           rot_weight_m_per_rad: float = DEFAULT_ROT_WEIGHT_M_PER_RAD) -> dict:
    """Interpolation error on held-out key frames: keep every ``every``-th key frame, rebuild the
    dense ground truth, and compare it with the corrected poses of the key frames left out.

    Returns a dict with ``n`` held out, ``trans_mean_m``, ``trans_max_m``, ``rot_mean_deg``,
    ``rot_max_deg`` — an upper-bound-style estimate of the dense ground truth's error (the held-out
    frames sit in gaps ``every`` times longer than the real ones).
    """
    ki = np.asarray(key_idx)
    kp = as_poses(key_poses)
    keep = np.zeros(ki.shape[0], dtype=bool)
    keep[::every] = True
    keep[-1] = True
    gt, inside = dense_ground_truth(ki[keep], kp[keep], odom, stamps, rot_weight_m_per_rad)
    held = ~keep
    e = relative(kp[held], gt[ki[held]])
    tr = np.hypot(e[:, 0], e[:, 1])
    rot = np.rad2deg(np.abs(e[:, 2]))
    return {"n": int(held.sum()), "trans_mean_m": float(tr.mean()), "trans_max_m": float(tr.max()),
            "rot_mean_deg": float(rot.mean()), "rot_max_deg": float(rot.max())}
