"""``hybridloc evaluate``: the seed paper's evaluation of a trained run (Table 2, Fig. 5, Fig. 6,
uncertainty quality). Writes REPORT/metrics.json, REPORT/report.md and PNGs (hybridloc.apps.evaluate)."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("evaluate", help="evaluate a trained network run (Table 2, Spearman, AURC, figures)")
    p.add_argument("--run", required=True, help="run folder from `hybridloc train`")
    p.add_argument("--data", required=True, help="dataset folder")
    p.add_argument("--split", default="test", help="split to evaluate (train, val, test)")
    p.add_argument("--out", required=True, help="report folder")
    p.add_argument("--mc-samples", type=int, default=32, help="T, MC-dropout samples per frame")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--max-trajectories", type=int, default=4, help="Fig. 5 panels for at most this many sequences")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=cmd_evaluate)


def cmd_evaluate(args) -> int:
    from hybridloc.apps.evaluate import evaluate

    rep = evaluate(args.run, args.data, args.out, args.split, args.mc_samples, args.seed, args.max_trajectories,
                   progress=not args.quiet)
    print(rep.summary_line())
    print(rep.out / "report.md")
    return 0
