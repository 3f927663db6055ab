"""The runs and measures of the real-log benchmark (:mod:`hybridloc.bench.reallogs`, which prints them).

* :func:`keyframes`: the one keyframe rule (a scan kept only after 0.5 m or 0.25 rad of odometry);
* :func:`trajectory_metrics`: Kümmerle relation error (Kümmerle et al., "On measuring the accuracy of
  SLAM algorithms", Auton. Robots 27(4), 2009) and position error against the dense ground truth;
* :func:`run_hybridloc` (hybridloc's ``mcl`` / ``amcl`` as :func:`hybridloc.eval.methods.make_method`
  builds them) and :func:`benchmark_log` (every rate and method of one log, nav2's AMCL through
  :mod:`hybridloc.bench.nav2_amcl`), each timed the same way: only the per-scan update call, the
  first scan (initialization and first step) left out.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc.geometry import compose, relative

__all__ = ["KEYFRAME_D_M", "KEYFRAME_A_RAD", "START_STD", "METHODS", "RATES", "PreparedLog", "keyframes",
           "trajectory_metrics", "dead_reckoning", "run_hybridloc", "benchmark_log"]

KEYFRAME_D_M, KEYFRAME_A_RAD = 0.5, 0.25
#: Known start: the first ground-truth pose with this spread (m, m, rad), for every method.
START_STD = (0.1, 0.1, 0.05)
METHODS = ("mcl", "amcl", "nav2")
RATES = ("full", "keyframed")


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


@dataclass
class PreparedLog:
    """A log ready to run: its sequence (times (N,), odom (N, 3), gt (N, 3), ranges (N, B)), map, relations."""

    name: str
    seq: object
    grid: object
    relations: object
    tolerance_s: float
    map_path: Path


def trajectory_metrics(stamps, est, gt, relations, tolerance_s: float) -> dict:
    """Relation error and position error of a trajectory: stamps (N,), est (N, 3), gt (N, 3).

    Returns ``rel_n``, ``rel_total``, ``rel_trans_m``, ``rel_rot_deg`` (Kümmerle means) and ``pos_median_m``,
    ``pos_p95_m``, ``pos_max_m``, ``share_over_0p5`` (fraction of scans more than 0.5 m off).
    """
    from hybridloc.formats.relations import relation_error
    from hybridloc.stats import position_errors

    r = relation_error(stamps, est, relations, tolerance_s=tolerance_s)
    e = position_errors(est, gt)
    return {"rel_n": r.n, "rel_total": r.n_total, "rel_trans_m": r.trans_mean_m, "rel_rot_deg": r.rot_mean_deg,
            "pos_median_m": float(np.median(e)), "pos_p95_m": float(np.quantile(e, 0.95)),
            "pos_max_m": float(e.max()), "share_over_0p5": float(np.mean(e > 0.5))}


def dead_reckoning(odom, start) -> np.ndarray:
    """Odometry (N, 3) moved rigidly so that its first pose is ``start`` (3,): (N, 3)."""
    o = np.asarray(odom, dtype=np.float64).reshape(-1, 3)
    return compose(np.broadcast_to(np.asarray(start, np.float64), o.shape), relative(o[:1], o))


def run_hybridloc(method: str, grid, lidar, times, odom, ranges, start, params, amcl_params, seed: int = 0,
                  progress: bool = True, desc: str = "") -> dict:
    """Run hybridloc's ``mcl`` or ``amcl`` method over a sequence: times (N,), odom (N, 3), ranges (N, B).

    Returns ``{"est": (N, 3), "update_s": s in step calls after the first scan, "steps": filter steps,
    "particles_mean": mean particle count after each filter step, "lost": scans with status 'lost'}``.
    """
    from tqdm import tqdm

    from hybridloc.eval.methods import make_method
    from hybridloc.sensors import Scan

    m = make_method(method, grid, lidar, np.random.default_rng(seed), mcl_params=params, amcl_params=amcl_params,
                    start_pose=np.asarray(start, np.float64))
    n = odom.shape[0]
    est, spent, steps, counts, lost = np.zeros((n, 3)), 0.0, 0, [], 0
    for i in tqdm(range(n), desc=desc or method, unit="scan", mininterval=2.0, disable=not progress, leave=False):
        scan = Scan.from_spec(np.asarray(ranges[i]), lidar, stamp=float(times[i]))
        o = np.asarray(odom[i], dtype=np.float64)
        t0 = time.perf_counter()
        out = m.step(None, None, scan, o, float(times[i]))
        dt = time.perf_counter() - t0
        spent += dt if i else 0.0
        est[i] = out.pose
        if out.timings_ms:
            steps += 1
            counts.append(m.mcl.n)
        lost += out.status == "lost"
    return {"est": est, "update_s": spent, "steps": steps, "lost": int(lost),
            "particles_mean": float(np.mean(counts)) if counts else float("nan")}


def _nav2_row(prep, idx, particles, seed, progress, desc, nav2_kld):
    from hybridloc.bench.nav2_amcl import Nav2Params, nav2_cov, run_nav2

    s = prep.seq
    p = Nav2Params().with_particles(particles, fixed=not nav2_kld)
    r = run_nav2(prep.grid, s.lidar, s.odom[idx], s.ranges[idx], s.gt[idx[0]], nav2_cov(START_STD), p, seed,
                 progress, desc)
    r["particles"] = f"{p.min_particles}-{p.max_particles}" if nav2_kld else p.max_particles
    return r


def _warm_up(prep, params, amcl_params) -> None:
    """Compile the numba kernels (first calls) before anything is timed."""
    s, k = prep.seq, min(20, prep.seq.num_frames)
    for m in ("mcl", "amcl"):
        run_hybridloc(m, prep.grid, s.lidar, s.times[:k], s.odom[:k], s.ranges[:k], s.gt[0], params, amcl_params,
                      progress=False)


def benchmark_log(prep: PreparedLog, params, amcl_params, particles: int, methods=METHODS, rates=RATES,
                  limit: int | None = None, seed: int = 0, progress: bool = True, nav2_kld: bool = False,
                  say=print, trajectories: dict | None = None) -> list[dict]:
    """Every (rate, method) row of one log: dicts of :func:`trajectory_metrics` plus ``log``, ``rate``,
    ``method``, ``scans``, ``steps``, ``particles``, ``ms_per_scan``, ``ms_per_step``. A method that cannot
    run (nav2 without its bindings) is left out with one line through ``say``. ``trajectories``, if given,
    receives ``{"<log>_<rate>_<method>": (stamps (K,), estimate (K, 3))}``."""
    from hybridloc.bench.nav2_amcl import Nav2Missing

    s = prep.seq
    n = s.num_frames if limit is None else min(limit, s.num_frames)
    times, gt = np.asarray(s.times[:n]), np.asarray(s.gt[:n])
    if "mcl" in methods or "amcl" in methods:
        _warm_up(prep, params, amcl_params)
    rows = []
    for rate in rates:
        idx = np.arange(n) if rate == "full" else keyframes(s.odom[:n])
        base = {"log": prep.name, "rate": rate, "scans": int(idx.size)}
        ref = trajectory_metrics(times[idx], dead_reckoning(s.odom[idx], gt[idx[0]]), gt[idx], prep.relations,
                                 prep.tolerance_s)
        rows.append(dict(base, method="odometry", steps=0, particles=0, **ref))
        for m in methods:
            desc = f"{prep.name} {rate} {m}"
            try:
                if m == "nav2":
                    r = _nav2_row(prep, idx, particles, seed, progress, desc, nav2_kld)
                else:
                    r = run_hybridloc(m, prep.grid, s.lidar, times[idx], s.odom[idx], s.ranges[idx], gt[idx[0]],
                                      params, amcl_params, seed, progress, desc)
                    r["particles"] = round(r["particles_mean"])
            except Nav2Missing as e:
                say(f"  {prep.name} {rate} nav2: skipped: {e}")
                continue
            met = trajectory_metrics(times[idx], r["est"], gt[idx], prep.relations, prep.tolerance_s)
            if trajectories is not None:
                trajectories[f"{prep.name}_{rate}_{m}"] = (times[idx], r["est"])
            ms = 1e3 * r["update_s"]  # the first scan (always a filter step) is not timed
            row = dict(base, method=m, steps=r["steps"], particles=r["particles"], **met,
                       ms_per_scan=ms / max(idx.size - 1, 1), ms_per_step=ms / max(r["steps"] - 1, 1))
            row.update({k: r[k] for k in ("lost", "call_s", "max_beams") if k in r})
            rows.append(row)
    return rows


