"""MCL tracking of the whole raw Intel Research Lab log (13,631 scans) on the built map, scan only.

Run (from the repository root; about 30-40 s on 2 cores)::

    nice -n 10 .venv/bin/hybridloc bench intel_mcl [--particles 2000] [--seed 0] [--out /tmp/intel_mcl.tum]

Starts from the first dense ground-truth pose (known start, no recovery), feeds every raw scan and
its raw odometry to :class:`hybridloc.mcl.MonteCarloLocalizer` on ``maps/intel.yaml``, and prints

* the Kümmerle relation error of the MCL trajectory on all relations of ``intel.relations``
  (goal: at most 0.05 m and 1 deg mean; the gmapping-corrected scans score 0.036 m, 0.56 deg),
* the same for the dense ground truth and raw odometry (references),
* status counts (never 'lost' is the goal), position error against the dense ground truth, and speed.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from hybridloc.resources import real_data_path, resource_path

HELP = "MCL tracking of the whole raw Intel Research Lab log: relation error, status, speed"

__all__ = ["track_intel"]


def track_intel(bag, corrected, relations, map_yaml, particles: int, seed: int, max_beams: int, sigma_hit: float,
        alpha: float, beam_weight: float = 0.3, update_min: float = 0.0, limit: int | None = None,
        out: str | None = None, config: str | None = None) -> dict:
    from tqdm import tqdm

    from hybridloc.datasets import build_intel
    from hybridloc.formats.relations import read_relations, relation_error
    from hybridloc.geometry import relative
    from hybridloc.grid import load_map
    from hybridloc.mcl import MCLParams, MonteCarloLocalizer
    from hybridloc.schema import load_config
    from hybridloc.sensors import Scan

    rl = build_intel(bag, corrected)
    rel = read_relations(relations)
    grid = load_map(map_yaml)
    over = {"n_particles": particles}
    params = dataclasses.replace(load_config(config).mcl if config else MCLParams(), **over)
    params.likelihood.max_beams = max_beams
    params.likelihood.sigma_hit_m = sigma_hit
    params.likelihood.beam_weight = beam_weight
    params.motion.update_min_d_m = update_min
    params.motion.update_min_a_rad = update_min
    for k in ("alpha1", "alpha2", "alpha3", "alpha4"):
        setattr(params.motion, k, alpha)
    n = rl.stamps.shape[0] if limit is None else min(limit, rl.stamps.shape[0])
    mcl = MonteCarloLocalizer(grid, params, np.random.default_rng(seed), lidar=rl.lidar)
    mcl.init_gaussian(rl.gt[0], np.diag([0.1**2, 0.1**2, np.deg2rad(5.0) ** 2]))
    est = np.zeros((n, 3))
    status = []
    fits = np.zeros(n)
    t0 = time.perf_counter()
    for i in tqdm(range(n), desc="intel mcl", unit="scan", mininterval=2.0):
        scan = Scan.from_spec(rl.ranges[i], rl.lidar, stamp=float(rl.stamps[i]))
        e = mcl.update(rl.odom[i], scan)
        est[i] = e.pose
        status.append(e.status)
        fits[i] = e.fit
    wall = time.perf_counter() - t0
    st = rl.stamps[:n]
    res = {
        "mcl": relation_error(st, est, rel, tolerance_s=0.001),
        "dense_gt": relation_error(st, rl.gt[:n], rel, tolerance_s=0.001),
        "raw_odom": relation_error(st, rl.odom[:n], rel, tolerance_s=0.001),
    }
    d = relative(rl.gt[:n], est)
    err = np.hypot(d[:, 0], d[:, 1])
    names, counts = np.unique(status, return_counts=True)
    if out:
        from hybridloc.formats.tum import write_tum

        write_tum(out, st, est)
    lost = np.nonzero(np.array(status) == "lost")[0]
    return {"relations": res, "lost_frames": lost, "lost_err_m": err[lost], "lost_fit": fits[lost],
            "status": dict(zip(names.tolist(), counts.tolist())), "pos_err_vs_dense_gt": err,
            "rot_err_vs_dense_gt_deg": np.rad2deg(np.abs(d[:, 2])), "wall_s": wall, "n": n,
            "particles": particles}


def add_arguments(ap) -> None:
    ap.add_argument("--bag", default=str(real_data_path("intel/intel.sort.bag", must_exist=False)))
    ap.add_argument("--corrected-log", default=str(real_data_path("intel/intel.gfs.log", must_exist=False)))
    ap.add_argument("--relations", default=str(real_data_path("intel/intel.relations", must_exist=False)))
    ap.add_argument("--map", default=str(resource_path("maps", "intel.yaml", must_exist=False)))
    ap.add_argument("--config", help="MCLParams YAML (default: MCLParams defaults)")
    ap.add_argument("--particles", type=int, default=2000)
    ap.add_argument("--max-beams", type=int, default=60)
    ap.add_argument("--sigma-hit", type=float, default=0.1)
    ap.add_argument("--alpha", type=float, default=0.5, help="odometry noise alpha1..4 (bursty stamps: 0.5)")
    ap.add_argument("--beam-weight", type=float, default=0.3,
                    help="likelihood tempering: per-beam log-likelihood factor (180 correlated beams)")
    ap.add_argument("--update-min", type=float, default=0.0,
                    help="update_min_d_m and update_min_a_rad (0: a filter step on every scan)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--limit", type=int, help="only the first N scans")
    ap.add_argument("--out", help="write the MCL trajectory as TUM here")


def run(a) -> int:
    r = track_intel(a.bag, a.corrected_log, a.relations, a.map, a.particles, a.seed, a.max_beams, a.sigma_hit, a.alpha,
            a.beam_weight, a.update_min, a.limit, a.out, a.config)
    print(f"Intel MCL: {r['n']} scans, {r['particles']} particles, max_beams {a.max_beams}, sigma_hit "
          f"{a.sigma_hit} m, alpha {a.alpha}, beam_weight {a.beam_weight}, update_min {a.update_min}, "
          f"seed {a.seed}: {r['wall_s']:.1f} s "
          f"({r['n'] / r['wall_s']:.0f} scans/s)")
    for k, v in r["relations"].items():
        print(f"  {k:9s} {v}")
    print(f"  status counts: {r['status']}")
    e = r["pos_err_vs_dense_gt"]
    print(f"  position error vs dense gt: median {np.median(e):.3f} m, p95 {np.quantile(e, 0.95):.3f} m, "
          f"max {e.max():.3f} m; heading median {np.median(r['rot_err_vs_dense_gt_deg']):.2f} deg")
    if r["lost_frames"].size:
        print(f"  frames with status 'lost': {r['lost_frames'].tolist()}; their position error vs dense gt: "
              f"max {r['lost_err_m'].max():.3f} m; their fit: {np.round(r['lost_fit'], 2).tolist()}")
    ok = (r["relations"]["mcl"].trans_mean_m <= 0.05 and r["relations"]["mcl"].rot_mean_deg <= 1.0
          and r["status"].get("lost", 0) == 0)
    print(f"  goal (<= 0.05 m and 1 deg mean, status never 'lost'): {'met' if ok else 'NOT met'}; "
          f"position error vs dense gt ever > 0.5 m: {'yes' if (e > 0.5).any() else 'no'}")
    return 0
