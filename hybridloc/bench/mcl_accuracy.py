"""MCL accuracy on simulated sequences (issue 5 acceptance): tracking and global localization
(``hybridloc bench mcl_accuracy``).

Run::

  hybridloc simulate --world restaurant --preset small --out /tmp/mcl_sim_restaurant
  hybridloc simulate --world office --preset small --out /tmp/mcl_sim_office
  hybridloc bench mcl_accuracy --restaurant /tmp/mcl_sim_restaurant --office /tmp/mcl_sim_office

Tracking: every sequence of each dataset from its true start pose with raw odometry and scans,
configs/mcl/default.yaml; goal mean position error <= 5 cm and mean heading error <= 1 deg.
Global localization: 50 seeded trials from a uniform start in the restaurant, configs/mcl/global.yaml;
goal >= 90 % within 0.25 m / 0.25 rad; prints the time to converge.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import numpy as np

from hybridloc.resources import resource_path

HELP = "MCL accuracy on simulated datasets: tracking from the true start, global localization trials"

__all__ = ["tracking_accuracy", "global_localization_trials", "dataset_sequences"]

def tracking_accuracy(sequences, params=None, seed: int = 0, init_sigma=(0.02, 0.02, 0.01)) -> dict:
    """Track every sequence from its true start pose with raw odometry and scans.

    Returns {'mean_pos_m', 'rmse_pos_m', 'max_pos_m', 'mean_head_deg', 'frames', 'per_sequence'}
    over all frames (errors of the estimate returned by ``update`` at every frame).
    """
    from hybridloc.geometry import angle_diff
    from hybridloc.grid import load_map
    from hybridloc.mcl import MCLParams, MonteCarloLocalizer
    from hybridloc.sensors import Scan

    params = params or MCLParams()
    grids, ep, eh, per = {}, [], [], []
    for k, s in enumerate(sequences):
        grid = grids.setdefault(str(s.map_path), load_map(s.map_path))
        loc = MonteCarloLocalizer(grid, params, np.random.default_rng(seed + k), s.lidar)
        loc.init_gaussian(s.gt[0], np.diag(np.square(init_sigma)))
        p, h = [], []
        for i in range(len(s)):
            e = loc.update(s.odom[i], Scan.from_spec(s.ranges[i], s.lidar, stamp=float(s.times[i])))
            p.append(float(np.hypot(*(e.pose[:2] - s.gt[i, :2]))))
            h.append(abs(float(angle_diff(e.pose[2], s.gt[i, 2]))))
        per.append({"name": s.name, "frames": len(s), "mean_pos_m": float(np.mean(p)),
                    "mean_head_deg": math.degrees(float(np.mean(h)))})
        ep += p
        eh += h
    ep, eh = np.asarray(ep), np.asarray(eh)
    return {"mean_pos_m": float(ep.mean()), "rmse_pos_m": float(np.sqrt(np.mean(ep**2))),
            "max_pos_m": float(ep.max()), "mean_head_deg": math.degrees(float(eh.mean())), "frames": int(ep.size),
            "per_sequence": per}


def global_localization_trials(sequences, params=None, trials: int = 50, tol_m: float = 0.25,
                               tol_rad: float = 0.25, progress: bool = True) -> dict:
    """Seeded global-localization trials from a uniform start (trial k: sequence k mod S, seed k).

    A trial converges when the estimate is within (tol_m, tol_rad) of the truth from some frame to
    the end of the sequence (the ROS amcl global-localization test tolerance is 0.25 m / 0.25 rad);
    its time to converge is that frame's time since the start. Returns the rate, times and the
    per-trial records.
    """
    from tqdm import tqdm

    from hybridloc.geometry import angle_diff
    from hybridloc.grid import load_map
    from hybridloc.mcl import MCLParams, MonteCarloLocalizer
    from hybridloc.sensors import Scan

    params = params or MCLParams()
    grids, rec = {}, []
    for k in tqdm(range(trials), desc="global localization", disable=not progress, leave=False):
        s = sequences[k % len(sequences)]
        grid = grids.setdefault(str(s.map_path), load_map(s.map_path))
        loc = MonteCarloLocalizer(grid, params, np.random.default_rng(k), s.lidar)
        loc.init_uniform()
        since, t0 = None, time.perf_counter()
        for i in range(len(s)):
            e = loc.update(s.odom[i], Scan.from_spec(s.ranges[i], s.lidar, stamp=float(s.times[i])))
            ok = (np.hypot(*(e.pose[:2] - s.gt[i, :2])) < tol_m and abs(angle_diff(e.pose[2], s.gt[i, 2])) < tol_rad)
            since = (since if since is not None else i) if ok else None
        rec.append({"trial": k, "sequence": s.name, "converged": since is not None,
                    "time_to_converge_s": None if since is None else float(s.times[since] - s.times[0]),
                    "frames_to_converge": since, "wall_s": time.perf_counter() - t0})
    times = [r["time_to_converge_s"] for r in rec if r["converged"]]
    return {"trials": trials, "converged": len(times), "rate": len(times) / trials,
            "median_time_s": float(np.median(times)) if times else None,
            "mean_time_s": float(np.mean(times)) if times else None,
            "max_time_s": float(np.max(times)) if times else None,
            "mean_wall_s": float(np.mean([r["wall_s"] for r in rec])), "records": rec}


def dataset_sequences(path) -> list:
    """Every sequence of the dataset folder ``path`` (train, val and test splits)."""
    from hybridloc.formats.sequence import Dataset

    d = Dataset(path)
    return [s for split in ("train", "val", "test") for s in d.sequences(split)]


def add_arguments(p) -> None:
    p.add_argument("--restaurant", default="/tmp/mcl_sim_restaurant")
    p.add_argument("--office", default="/tmp/mcl_sim_office")
    p.add_argument("--trials", type=int, default=50)
    p.add_argument("--tracking-config", default=str(resource_path("configs", "mcl/default.yaml", must_exist=False)))
    p.add_argument("--global-config", default=str(resource_path("configs", "mcl/global.yaml", must_exist=False)))
    p.add_argument("--json", help="also write the figures to this JSON file")


def run(a) -> int:
    from hybridloc.schema import load_config

    out = {}
    track = load_config(a.tracking_config).mcl  # configs/mcl/*.yaml hold an ``mcl:`` section of the one schema
    for name, path in (("restaurant", a.restaurant), ("office", a.office)):
        if not Path(path).is_dir():
            print(f"{name}: no dataset at {path} (run hybridloc simulate first)")
            continue
        r = tracking_accuracy(dataset_sequences(path), track)
        out[f"tracking_{name}"] = r
        ok = r["mean_pos_m"] <= 0.05 and r["mean_head_deg"] <= 1.0
        print(f"tracking {name}: {r['frames']} frames, mean position error {r['mean_pos_m'] * 100:.2f} cm "
              f"(RMSE {r['rmse_pos_m'] * 100:.2f}, max {r['max_pos_m'] * 100:.2f}), mean heading error "
              f"{r['mean_head_deg']:.3f} deg  [goal 5 cm / 1 deg: {'met' if ok else 'NOT met'}]")
    if Path(a.restaurant).is_dir() and a.trials > 0:
        g = global_localization_trials(dataset_sequences(a.restaurant), load_config(a.global_config).mcl,
                                       trials=a.trials)
        out["global_restaurant"] = g
        print(f"global localization restaurant: {g['converged']}/{g['trials']} converged ({g['rate'] * 100:.0f} %, "
              f"goal >= 90 %: {'met' if g['rate'] >= 0.9 else 'NOT met'}); time to converge median "
              f"{g['median_time_s']:.2f} s, mean {g['mean_time_s']:.2f} s, max {g['max_time_s']:.2f} s; "
              f"wall time per trial {g['mean_wall_s']:.2f} s")
    if a.json:
        from hybridloc.io_utils import atomic_write_text

        atomic_write_text(a.json, json.dumps(out, indent=2))
    return 0
