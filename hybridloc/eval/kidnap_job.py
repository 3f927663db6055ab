"""What ``hybridloc kidnap`` runs: load data, cache network outputs, run trials, write the report.

Writes to ``--out``: ``results.json`` (config, per-trial results, per-method summary),
``summary.md`` (the table) and ``summary.png`` (recovery rate and time to recover per method).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hybridloc.errors import ConfigError


def kidnap_job(args) -> str:
    from hybridloc.config import params_to_dict
    from hybridloc.eval.kidnap import KidnapConfig, config_dict, run_experiment, summarize, summary_markdown
    from hybridloc.eval.methods import NEEDS_NETWORK, PredictionCache
    from hybridloc.eval.replay import write_json
    from hybridloc.formats import Dataset
    from hybridloc.schema import load_config

    ds = Dataset(args.data)
    seqs = [s for s in ds.sequences(args.split) if s.gt is not None]
    if not seqs:
        raise ConfigError(f"{args.data}: split {args.split!r} has no sequences with ground truth")
    map_path = args.map or seqs[0].map_path
    if map_path is None:
        raise ConfigError(f"{args.data}: the sequences name no map; pass --map")
    lc = load_config(args.config)
    mcl_cfg, hybrid_cfg = params_to_dict(lc.mcl), params_to_dict(lc.hybrid)
    cfg = KidnapConfig(methods=tuple(args.methods), trials=args.trials, kidnaps_per_trial=args.kidnaps,
                       segment_s=args.segment_s, budget_s=args.budget_s, seed=args.seed,
                       cold_start=not args.no_cold_start, mcl_config=mcl_cfg, hybrid_config=hybrid_cfg)
    cache = None
    if set(cfg.methods) & NEEDS_NETWORK:
        if not args.model:
            raise ConfigError(f"methods {sorted(set(cfg.methods) & NEEDS_NETWORK)} need --model RUN")
        from hybridloc.net import Gate, Predictor

        pred = Predictor.load(args.model, mc_samples=args.mc_samples, seed=args.seed)
        gate = Gate.load(args.model, percentile=int(lc.hybrid.gate.percentile))
        refs = np.array([(s, i) for s, seq in enumerate(seqs) for i in range(len(seq))])
        cache = PredictionCache.build(pred, gate, seqs, refs)
    results = run_experiment(cfg, map_path, seqs, cache, seqs[0].lidar, workers=args.workers, backend=args.backend)
    summary = summarize(results, cfg)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_json(out / "results.json", {"config": config_dict(cfg), "data": str(args.data), "model": args.model,
                                      "summary": summary, "trials": results})
    md = summary_markdown(summary, cfg, title=f"Kidnapping recovery: {Path(args.data).name}")
    from hybridloc.io_utils import atomic_path, atomic_write_text

    atomic_write_text(out / "summary.md", md)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hybridloc.eval.plots import plot_kidnap_summary

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    plot_kidnap_summary(a, b, summary)
    with atomic_path(out / "summary.png", ".png") as tmp:
        fig.savefig(tmp, dpi=110, bbox_inches="tight", format="png")
    plt.close(fig)
    return md
