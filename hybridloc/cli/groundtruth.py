"""``hybridloc groundtruth``: a raw bag + its ``.relations`` -> a sequence with dense ground truth.

Thin over :func:`hybridloc.datasets.fromrelations.import_relations` (pose graph over the relation
stamps, robust solve, k-fold hold-out, dense ground truth along raw odometry); prints the figures
that the sequence header's ``meta`` also holds.
"""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("groundtruth", help="dense ground truth of a raw bag from its .relations (pose graph)")
    p.add_argument("--log", required=True, help="raw ROS bag (LaserScan + Odometry)")
    p.add_argument("--relations", required=True, help="relations file (t1 t2 dx dy dz roll pitch yaw)")
    p.add_argument("--out", required=True, help="sequence directory to write")
    p.add_argument("--folds", type=int, default=10, help="k of the k-fold hold-out (0: none; default 10)")
    p.add_argument("--seed", type=int, default=0, help="how relations are dealt into folds (default 0)")
    p.add_argument("--solver", choices=("scipy", "gtsam"), default="scipy",
                   help="final solve (gtsam: optional extra; records its agreement with scipy)")
    p.add_argument("--tolerance-ms", type=float, default=1.0,
                   help="a relation stamp matches the nearest scan within this (default 1 ms)")
    p.add_argument("--max-odom-gap", type=float, default=5.0,
                   help="no odometry edge across a gap in the odometry longer than this (s, default 5)")
    p.add_argument("--no-time-offset", action="store_true", help="do not fit the scan-odometry time offset")
    p.add_argument("--keyframes-only", action="store_true", help="write only the graph nodes (solved poses)")
    p.add_argument("--map", help="map_server YAML this sequence belongs to (stored in the header)")
    p.add_argument("--scan-topic")
    p.add_argument("--odom-topic")
    p.set_defaults(func=cmd_groundtruth)


def _line(name: str, s: dict | None) -> str:
    if not s or not s.get("n"):
        return f"  {name:<22} none"
    return (f"  {name:<22} {s['n']:5d} relations: translational mean {s['trans_mean_m']:.4f} m, "
            + (f"median {s['trans_median_m']:.4f} m, " if "trans_median_m" in s else "")
            + (f"max {s['trans_max_m']:.3f} m, " if "trans_max_m" in s else f"std {s['trans_std_m']:.4f} m, ")
            + f"rotational mean {s['rot_mean_deg']:.3f} deg")


def cmd_groundtruth(args) -> int:
    from hybridloc.datasets.fromrelations import import_relations

    seq, rl = import_relations(args.log, args.relations, args.out, keyframes_only=args.keyframes_only,
                               map_yaml=args.map, progress=True, tolerance_s=args.tolerance_ms * 1e-3,
                               max_odom_gap_s=args.max_odom_gap, folds=args.folds, seed=args.seed,
                               solver=args.solver, time_offset=not args.no_time_offset,
                               scan_topic=args.scan_topic, odom_topic=args.odom_topic)
    m = rl.meta
    gm = m["graph"]
    print(f"graph: {gm['nodes']} nodes, {gm['relations_used']}/{gm['relations']} relations "
          f"({gm['relations_unmatched']} unmatched, {gm['relations_same_scan']} within one scan), "
          f"{gm['odometry_edges']} odometry edges ({gm['odometry_gaps_cut']} cut at odometry gaps)")
    nm = m["noise_model"]
    print("noise model (ML): relation sigma {:.4f} m {:.4f} m {:.3f} deg; odometry sigma per sqrt(m) {:.4f} {:.4f} m "
          "{:.3f} deg, per sqrt(rad) {:.4f} {:.4f} m {:.3f} deg; nu {:.2f}; odometry read at scan stamp {:+.3f} s"
          .format(*nm["relation_sigma_m_m_rad"][:2], _deg(nm["relation_sigma_m_m_rad"][2]),
                  *nm["odom_sigma_per_sqrt_m"][:2], _deg(nm["odom_sigma_per_sqrt_m"][2]),
                  *nm["odom_sigma_per_sqrt_rad"][:2], _deg(nm["odom_sigma_per_sqrt_rad"][2]), nm["nu"],
                  m["odom_time_offset_s"]))
    if "solver_agreement" in m:
        a = m["solver_agreement"]
        print(f"gtsam vs scipy: largest pose difference {a['max_dxy_m']:.2e} m, {_deg(a['max_dtheta_rad']):.2e} deg")
    h = m["holdout"]
    if h:
        print(f"held out ({h['folds']}-fold, seed {h['seed']}, {h['unscored']} not scorable):")
        print(_line("all held-out", h))
        print(_line(f"loop closures > {h['loop_closure_s']:g} s", h["loop_closures"]))
    print(_line("in-sample (all)", m["in_sample"]))
    print(_line("raw odometry (all)", m["raw_odometry"]))
    print(f"{seq.path}: {len(seq)} frames, {seq.lidar.num_beams} beams, gt: yes, "
          f"{float(seq.times[-1] - seq.times[0]):.1f} s")
    return 0


def _deg(rad: float) -> float:
    import math

    return math.degrees(rad)
