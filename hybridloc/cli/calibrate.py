"""``hybridloc calibrate``: fit the odometry noise and the scan model to a robot from a sequence with ground truth."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("calibrate", help="fit odometry noise and likelihood-field parameters from a sequence with "
                       "ground truth; write a config", description="Fit alpha1..4 (maximum likelihood of the "
                       "ground-truth motion given odometry), the range noise and the likelihood field "
                       "(z_hit, z_rand, sigma_hit, correlation length) at the ground-truth poses; print them with "
                       "their uncertainty and the tracking error before and after; write a config file.")
    p.add_argument("--sequence", required=True, help="sequence folder with ground truth")
    p.add_argument("--out", required=True, help="config YAML to write (mcl: and hybrid: sections)")
    p.add_argument("--map", help="map YAML (default: the sequence's own map)")
    p.add_argument("--relations", help="Kümmerle .relations file: also report the relation error")
    p.add_argument("--config", help="base config (default configs/hybrid/default.yaml)")
    p.add_argument("--tolerance-s", type=float, default=0.002, help="relation stamps match scans within this (s)")
    p.add_argument("--max-scans", type=int, default=1500, help="scans used by the scan-model fits (seeded subsample)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.set_defaults(func=cmd_calibrate)


def cmd_calibrate(args) -> int:
    from hybridloc.apps.calibrate import calibrate

    rep = calibrate(args.sequence, args.out, map_path=args.map, relations=args.relations, config=args.config,
                    tolerance_s=args.tolerance_s, max_scans=args.max_scans, seed=args.seed, progress=not args.quiet)
    print(rep.summary_text())
    return 0
