"""The runs and measures of the real-log benchmark (:mod:`hybridloc.bench.reallogs`, which prints them).

:func:`benchmark_log`: every rate and method of one log — hybridloc's ``mcl`` / ``amcl`` through
:func:`hybridloc.eval.tracking.track`, nav2's AMCL through :mod:`hybridloc.bench.nav2_amcl` — each timed
the same way (only the per-scan update call, the first scan left out) and measured by
:func:`hybridloc.eval.tracking.trajectory_metrics`; the keyframe rule is
:func:`hybridloc.eval.tracking.keyframes`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc.eval.tracking import START_STD, dead_reckoning, keyframes, track, trajectory_metrics

__all__ = ["METHODS", "RATES", "PreparedLog", "benchmark_log"]

KEYFRAME_D_M, KEYFRAME_A_RAD = 0.5, 0.25
METHODS = ("mcl", "amcl", "nav2")
RATES = ("full", "keyframed")


@dataclass
class PreparedLog:
    """A log ready to run: its sequence (times (N,), odom (N, 3), gt (N, 3), ranges (N, B)), map, relations."""

    name: str
    seq: object
    grid: object
    relations: object
    tolerance_s: float
    map_path: Path


def _angles(seq, idx):
    """Per-scan beam-0 angles (K,) of a version-2 sequence at ``idx``, else None."""
    return None if seq.angle_min is None else np.asarray(seq.angle_min)[idx]


def _nav2_row(prep, idx, particles, seed, progress, desc, nav2_kld):
    from hybridloc.bench.nav2_amcl import Nav2Params, nav2_cov, run_nav2

    s = prep.seq
    p = Nav2Params().with_particles(particles, fixed=not nav2_kld)
    r = run_nav2(prep.grid, s.lidar, s.odom[idx], s.ranges[idx], s.gt[idx[0]], nav2_cov(START_STD), p, seed,
                 progress, desc, angle_min=_angles(s, idx))
    r["particles"] = f"{p.min_particles}-{p.max_particles}" if nav2_kld else p.max_particles
    return r


def _warm_up(prep, params, amcl_params) -> None:
    """Compile the numba kernels (first calls) before anything is timed."""
    s, k = prep.seq, min(20, prep.seq.num_frames)
    for m in ("mcl", "amcl"):
        track(m, prep.grid, s.lidar, s.times[:k], s.odom[:k], s.ranges[:k], s.gt[0], params, amcl_params,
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
                    r = track(m, prep.grid, s.lidar, times[idx], s.odom[idx], s.ranges[idx], gt[idx[0]],
                              params, amcl_params, seed, progress, desc, angle_min=_angles(s, idx))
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


