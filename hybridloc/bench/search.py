"""The global scan search on one sequence: how often one scan names its place (``hybridloc bench search``).

For ``--scans`` frames drawn at random (``--seed``) from a sequence with ground truth, the whole map is searched for
the frame's scan (:class:`hybridloc.mcl.globalsearch.GlobalSearch`, the shipped ``hybrid.search`` parameters and
the ``mcl.likelihood`` field of ``--config``) and the places it returns are compared with the truth. Printed: the
seconds per search, the share of scans whose truth (within ``--tol-m`` and ``--tol-deg``) is the best place and
among all the places, the share where the scan *names* the best place (it beats the runner-up by
``switch.margin``: :mod:`hybridloc.hybrid.search`) and how often a named place is the truth.

Example: ``hybridloc bench search --data data/intel_ds --split test --map maps/intel.yaml``.
"""

from __future__ import annotations

import math
import time

import numpy as np

HELP = "global scan search: how often one scan finds its place on the whole map"


def add_arguments(p) -> None:
    p.add_argument("--data", required=True, help="dataset folder (with split.yaml) or one sequence folder")
    p.add_argument("--split", default="test", help="split whose first sequence is used (a dataset)")
    p.add_argument("--map", default=None, help="map YAML (default: the sequence's own)")
    p.add_argument("--config", default=None, help="config file (default: configs/hybrid/default.yaml)")
    p.add_argument("--scans", type=int, default=60, help="frames searched")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--tol-m", type=float, default=1.0)
    p.add_argument("--tol-deg", type=float, default=10.0)


def run(args) -> int:
    from hybridloc.apps.kidnap import experiment_sequences
    from hybridloc.errors import ConfigError
    from hybridloc.geometry import angle_diff
    from hybridloc.grid import load_map
    from hybridloc.hybrid.search import names_place
    from hybridloc.mcl import LikelihoodField
    from hybridloc.mcl.globalsearch import GlobalSearch
    from hybridloc.schema import load_config
    from hybridloc.sensors import Scan

    if args.scans < 1:
        raise ConfigError(f"--scans must be >= 1, got {args.scans}")
    seqs, map_path = experiment_sequences(args.data, args.split, args.map)
    seq, cfg = seqs[0], load_config(args.config)
    grid, lidar = load_map(map_path), seqs[0].lidar
    field = LikelihoodField(grid, cfg.mcl.likelihood, range_max_m=lidar.range_max_m)
    search = GlobalSearch(grid, field, cfg.hybrid.search)
    margin = cfg.hybrid.switch.margin
    gt, ranges = np.asarray(seq.gt), np.asarray(seq.ranges)
    idx = np.sort(np.random.default_rng(args.seed).choice(len(gt), size=min(args.scans, len(gt)), replace=False))
    rank, named, secs = [], [], []
    for i in idx:
        e = field.endpoints(Scan(ranges[i], lidar.angle_min_rad, lidar.angle_increment_rad, lidar.range_min_m,
                                 lidar.range_max_m), lidar.mount_pose)
        t0 = time.perf_counter()
        places, fits = search.places(e)
        secs.append(time.perf_counter() - t0)
        d = np.hypot(places[:, 0] - gt[i, 0], places[:, 1] - gt[i, 1])
        a = np.abs(angle_diff(places[:, 2], gt[i, 2]))
        ok = (d < args.tol_m) & (a < math.radians(args.tol_deg))
        rank.append(int(np.argmax(ok)) if ok.any() else -1)
        named.append(names_place(fits, margin))
    rank, named = np.array(rank), np.array(named)
    first = rank == 0
    print(f"{seq.name}: {len(idx)} scans, {search.positions.shape[0]} lattice positions x "
          f"{search.headings.shape[0]} headings ({search.step_m:g} m), {np.median(secs):.3f} s per search (median)")
    print(f"  truth ({args.tol_m:g} m, {args.tol_deg:g} deg) the best place: {first.mean():.3f}; "
          f"among the {cfg.hybrid.search.places} places: {(rank >= 0).mean():.3f}")
    right = f"{first[named].mean():.3f}" if named.any() else "n/a"
    print(f"  named by the scan (best beats the runner-up by {margin:g} per beam): {named.mean():.3f}; "
          f"of those the truth: {right}")
    return 0
