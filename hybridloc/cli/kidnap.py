"""``hybridloc kidnap``: the kidnapping-recovery experiment over a dataset's test split.

Defaults come from :class:`hybridloc.eval.kidnap.KidnapConfig` (the experiment) and from the keyword
defaults of :func:`hybridloc.apps.kidnap.kidnap` (the run), never from this module.
"""

from __future__ import annotations


def _defaults() -> dict:
    import dataclasses
    import inspect

    from hybridloc.apps.kidnap import kidnap
    from hybridloc.eval.kidnap import KidnapConfig

    d = {f.name: f.default for f in dataclasses.fields(KidnapConfig) if f.default is not dataclasses.MISSING}
    d.update({k: p.default for k, p in inspect.signature(kidnap).parameters.items()
              if p.default is not inspect.Parameter.empty})
    return d


def register(sub) -> None:
    from hybridloc.eval.backends import BACKENDS
    from hybridloc.eval.methods import METHODS
    from hybridloc.net.runtime import RUNTIMES

    d = _defaults()
    p = sub.add_parser("kidnap", help="kidnapping-recovery experiment comparing methods on the same kidnaps")
    p.add_argument("--data", required=True, help="dataset folder (sequences + split.yaml)")
    p.add_argument("--model", help="trained run folder (needed by e2e*, hybrid*)")
    p.add_argument("--split", default=d["split"])
    p.add_argument("--map", help="map YAML (default: the sequences' map)")
    p.add_argument("--config", help="YAML with 'mcl:' and 'hybrid:' sections")
    p.add_argument("--methods", nargs="+", default=list(d["methods"]), help=f"subset of {' '.join(METHODS)}")
    p.add_argument("--trials", type=int, default=d["trials"])
    p.add_argument("--kidnaps", type=int, default=d["kidnaps_per_trial"], help="kidnaps per trial")
    p.add_argument("--segment-s", type=float, default=d["segment_s"], help="time between kidnaps (s)")
    p.add_argument("--budget-s", type=float, default=d["budget_s"], help="recovery budget (s)")
    p.add_argument("--no-cold-start", action="store_true", help="skip the cold-start runs")
    p.add_argument("--seed", type=int, default=d["seed"])
    p.add_argument("--mc-samples", type=int, default=d["mc_samples"])
    p.add_argument("--runtime", choices=list(RUNTIMES), default="torch",
                   help="network runtime: torch (the checkpoint) or onnx (RUN/model.onnx from 'hybridloc export')")
    p.add_argument("--workers", type=int, default=d["workers"], help="processes (local backend)")
    p.add_argument("--backend", choices=list(BACKENDS), default=d["backend"])
    p.add_argument("--out", required=True)
    p.set_defaults(func=cmd_kidnap)


def cmd_kidnap(args) -> int:
    from hybridloc.apps.kidnap import kidnap

    rep = kidnap(args.data, args.out, model=args.model, split=args.split, map_path=args.map, config=args.config,
                 mc_samples=args.mc_samples, workers=args.workers, backend=args.backend, runtime=args.runtime,
                 methods=tuple(args.methods), trials=args.trials, kidnaps_per_trial=args.kidnaps,
                 segment_s=args.segment_s, budget_s=args.budget_s, seed=args.seed,
                 cold_start=not args.no_cold_start)
    print(rep.markdown)
    print(f"report: {args.out}")
    return 0
