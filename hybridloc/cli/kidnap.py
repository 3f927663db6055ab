"""``hybridloc kidnap``: the kidnapping-recovery experiment over a dataset's test split."""

from __future__ import annotations


def register(sub) -> None:
    from hybridloc.eval.methods import METHODS

    p = sub.add_parser("kidnap", help="kidnapping-recovery experiment comparing methods on the same kidnaps")
    p.add_argument("--data", required=True, help="dataset folder (sequences + split.yaml)")
    p.add_argument("--model", help="trained run folder (needed by e2e*, hybrid*)")
    p.add_argument("--split", default="test")
    p.add_argument("--map", help="map YAML (default: the sequences' map)")
    p.add_argument("--config", help="YAML with 'mcl:' and 'hybrid:' sections")
    p.add_argument("--methods", nargs="+", default=list(METHODS), help=f"subset of {' '.join(METHODS)}")
    p.add_argument("--trials", type=int, default=10)
    p.add_argument("--kidnaps", type=int, default=10, help="kidnaps per trial")
    p.add_argument("--segment-s", type=float, default=15.0, help="time between kidnaps (s)")
    p.add_argument("--budget-s", type=float, default=10.0, help="recovery budget (s)")
    p.add_argument("--no-cold-start", action="store_true", help="skip the cold-start runs")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--mc-samples", type=int, default=32)
    p.add_argument("--workers", type=int, default=2, help="processes (local backend)")
    p.add_argument("--backend", choices=["process", "ray"], default="process")
    p.add_argument("--out", required=True)
    p.set_defaults(func=cmd_kidnap)


def cmd_kidnap(args) -> int:
    from hybridloc.eval.kidnap_job import kidnap_job

    summary_md = kidnap_job(args)
    print(summary_md)
    print(f"report: {args.out}")
    return 0
