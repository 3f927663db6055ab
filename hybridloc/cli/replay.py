"""``hybridloc replay``: replay a recorded or simulated sequence through a localization method."""

from __future__ import annotations


def register(sub) -> None:
    from hybridloc.net.runtime import RUNTIMES

    p = sub.add_parser("replay", help="replay a sequence through a method and write trajectories, metrics, figures",
                       description="Replay a sequence (or 'demo') through a method. Writes estimate.tum and "
                                   "groundtruth.tum (TUM, readable by evo), metrics.json and figures to --out.")
    p.add_argument("--sequence", required=True, help="sequence folder, or 'demo' for the built-in demo")
    p.add_argument("--map", help="map YAML (default: the sequence's own map)")
    p.add_argument("--model", help="trained run folder (needed by e2e*, hybrid*)")
    p.add_argument("--config", help="config file (hybridloc.schema; default configs/hybrid/default.yaml)")
    p.add_argument("--kidnap", type=int, default=0, metavar="K", help="teleport the robot K times")
    p.add_argument("--method", default=None, help="mcl, amcl, e2e, e2e-gated, hybrid, hybrid-nogate "
                                                  "(default: hybrid with --model, else mcl)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--mc-samples", type=int, default=32, help="T, MC-dropout samples per frame")
    p.add_argument("--runtime", choices=list(RUNTIMES), default="torch",
                   help="network runtime: torch (the checkpoint) or onnx (RUN/model.onnx from 'hybridloc export')")
    p.add_argument("--animate", action="store_true", help="also write particles.gif")
    p.add_argument("--relations", help="Kümmerle .relations file: relation error in metrics.json and the summary")
    p.add_argument("--tolerance-s", type=float, default=0.002, help="relation stamps match scans within this (s)")
    p.add_argument("--bag", metavar="OUT", help="also write the result as a ROS 2 bag (/amcl_pose, /tf, "
                   "/particle_cloud) for RViz / Foxglove")
    p.add_argument("--out", default=None, help="output folder (default: reports/replay-<sequence>)")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.set_defaults(func=cmd_replay)


def cmd_replay(args) -> int:
    from pathlib import Path

    if args.sequence == "demo":
        from hybridloc.apps.demo import run_demo

        print(run_demo(out=args.out, seed=args.seed, progress=not args.quiet).text)
        return 0
    from hybridloc.apps.replay import replay

    out = Path(args.out or f"reports/replay-{Path(args.sequence).name}")
    res = replay(args.sequence, out, method=args.method, map_path=args.map, model=args.model, config=args.config,
                 kidnaps=args.kidnap, seed=args.seed, mc_samples=args.mc_samples, animate=args.animate,
                 progress=not args.quiet, relations=args.relations, tolerance_s=args.tolerance_s, bag=args.bag,
                 runtime=args.runtime)
    print(res.summary_text())
    print(f"report: {out}")
    return 0
