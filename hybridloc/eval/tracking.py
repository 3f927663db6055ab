"""Tracking a recorded sequence from a known start: the runs and measures the real-log benchmark,
``hybridloc calibrate`` and ``hybridloc label`` share.

* :func:`keyframes`: the one keyframe rule (a scan kept only after 0.5 m or 0.25 rad of odometry);
* :func:`trajectory_metrics`: Kümmerle relation error (Kümmerle et al., "On measuring the accuracy of
  SLAM algorithms", Auton. Robots 27(4), 2009) and position error against the dense ground truth;
* :func:`dead_reckoning`: raw odometry moved onto a start pose (the reference row of a table);
* :func:`track`: hybridloc's ``mcl`` or ``amcl`` method (as :func:`hybridloc.eval.methods.make_method`
  builds them) over a sequence, timed per update call (the first scan left out).
"""

from __future__ import annotations

import time

import numpy as np

from hybridloc.geometry import compose, relative

__all__ = ["KEYFRAME_D_M", "KEYFRAME_A_RAD", "START_STD", "keyframes", "trajectory_metrics", "dead_reckoning",
           "track"]

#: The keyframe rule of the real-log benchmark: a scan is kept after this much odometry (m, rad).
KEYFRAME_D_M, KEYFRAME_A_RAD = 0.5, 0.25
#: Known start: the first ground-truth pose with this spread (m, m, rad), for every method.
START_STD = (0.1, 0.1, 0.05)


def keyframes(odom, d_m: float = KEYFRAME_D_M, a_rad: float = KEYFRAME_A_RAD) -> np.ndarray:
    """Indices (K,) of the scans kept at a keyframe rate: the first, then each scan whose odometry pose
    (N, 3) is at least ``d_m`` away from, or turned at least ``a_rad`` from, the last kept one."""
    o = np.asarray(odom, dtype=np.float64).reshape(-1, 3)
    keep = [0] if o.shape[0] else []
    for i in range(1, o.shape[0]):
        d = relative(o[keep[-1]], o[i])
        if np.hypot(d[0], d[1]) >= d_m or abs(d[2]) >= a_rad:
            keep.append(i)
    return np.asarray(keep, dtype=np.int64)


def trajectory_metrics(stamps, est, gt, relations=None, tolerance_s: float = 0.002) -> dict:
    """Relation error and position error of a trajectory: stamps (N,), est (N, 3), gt (N, 3).

    Returns ``pos_median_m``, ``pos_p95_m``, ``pos_max_m``, ``share_over_0p5`` (fraction of scans more than
    0.5 m off) and, with ``relations``, ``rel_n``, ``rel_total``, ``rel_trans_m``, ``rel_rot_deg``
    (Kümmerle means; relation stamps are matched to scans within ``tolerance_s``).
    """
    from hybridloc.formats.relations import relation_error
    from hybridloc.stats import position_errors

    e = position_errors(est, gt)
    out = {"pos_median_m": float(np.median(e)), "pos_p95_m": float(np.quantile(e, 0.95)),
           "pos_max_m": float(e.max()), "share_over_0p5": float(np.mean(e > 0.5))}
    if relations is not None:
        r = relation_error(stamps, est, relations, tolerance_s=tolerance_s)
        out.update({"rel_n": r.n, "rel_total": r.n_total, "rel_trans_m": r.trans_mean_m, "rel_rot_deg": r.rot_mean_deg})
    return out


def dead_reckoning(odom, start) -> np.ndarray:
    """Odometry (N, 3) moved rigidly so that its first pose is ``start`` (3,): (N, 3)."""
    o = np.asarray(odom, dtype=np.float64).reshape(-1, 3)
    return compose(np.broadcast_to(np.asarray(start, np.float64), o.shape), relative(o[:1], o))


def track(method: str, grid, lidar, times, odom, ranges, start, params, amcl_params=None, seed: int = 0,
          progress: bool = True, desc: str = "", angle_min=None) -> dict:
    """Run hybridloc's ``mcl`` or ``amcl`` method from a known start over a sequence: times (N,), odom
    (N, 3), ranges (N, B), angle_min (N,) per-scan beam-0 angles (rad) or None (the lidar's); ``start``
    (3,) is spread by :data:`START_STD`.

    Returns ``{"est": (N, 3), "fit": (N,) scan fits, "status": (N,) str, "update_s": s in step calls after
    the first scan, "steps": filter steps, "particles_mean": mean particle count after each filter step,
    "lost": scans with status 'lost'}``.
    """
    from tqdm import tqdm

    from hybridloc.eval.methods import make_method
    from hybridloc.sensors import Scan

    m = make_method(method, grid, lidar, np.random.default_rng(seed), mcl_params=params, amcl_params=amcl_params,
                    start_pose=np.asarray(start, np.float64))
    n = np.asarray(odom).shape[0]
    est, fit, status, spent, steps, counts = np.zeros((n, 3)), np.zeros(n), [], 0.0, 0, []
    for i in tqdm(range(n), desc=desc or method, unit="scan", mininterval=2.0, disable=not progress, leave=False):
        scan = Scan.from_spec(np.asarray(ranges[i]), lidar, stamp=float(times[i]))
        if angle_min is not None:
            scan.angle_min = float(angle_min[i])
        o = np.asarray(odom[i], dtype=np.float64)
        t0 = time.perf_counter()
        out = m.step(None, None, scan, o, float(times[i]))
        spent += (time.perf_counter() - t0) if i else 0.0
        est[i] = out.pose
        fit[i] = out.fit
        status.append(out.status)
        if out.timings_ms:
            steps += 1
            counts.append(m.mcl.n)
    return {"est": est, "fit": fit, "status": np.asarray(status), "update_s": spent, "steps": steps,
            "lost": int(sum(s == "lost" for s in status)),
            "particles_mean": float(np.mean(counts)) if counts else float("nan")}
