"""What ``hybridloc kidnap`` runs: load data, cache network outputs, run trials, write the report.

Writes to ``out``: ``results.json`` (config, per-trial results, per-method summary), ``summary.md``
(the table) and ``summary.png`` (recovery rate and time to recover per method).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc.errors import ConfigError
from hybridloc.eval.kidnap import KidnapConfig

__all__ = ["KidnapReport", "kidnap", "experiment_sequences"]


@dataclass
class KidnapReport:
    """What :func:`kidnap` returns.

    Attributes:
        config: the experiment settings; results: one dict per trial; summary: per method
        (:func:`hybridloc.eval.kidnap.summarize`); markdown: the table of ``summary.md``; out: the folder.
    """

    config: KidnapConfig
    results: list
    summary: dict
    markdown: str
    out: Path


def experiment_sequences(data, split: str, map_path=None) -> tuple[list, Path]:
    """The sequences of ``split`` with ground truth and the map they run on (``map_path`` or their own)."""
    from hybridloc.formats import Dataset

    seqs = [s for s in Dataset(data).sequences(split) if s.gt is not None]
    if not seqs:
        raise ConfigError(f"{data}: split {split!r} has no sequences with ground truth")
    map_path = map_path or seqs[0].map_path
    if map_path is None:
        raise ConfigError(f"{data}: the sequences name no map; pass --map")
    return seqs, Path(map_path)


def _prediction_cache(model, seqs, methods, gate_percentile: float, mc_samples: int, seed: int, progress: bool,
                      runtime: str = "torch"):
    from hybridloc.eval.methods import NEEDS_NETWORK, PredictionCache

    if not set(methods) & NEEDS_NETWORK:
        return None
    if not model:
        raise ConfigError(f"methods {sorted(set(methods) & NEEDS_NETWORK)} need --model RUN")
    from hybridloc.net import Gate
    from hybridloc.net.runtime import load_predictor

    pred = load_predictor(model, runtime, mc_samples=mc_samples, seed=seed)
    gate = Gate.load(model, percentile=int(gate_percentile))
    refs = np.array([(s, i) for s, seq in enumerate(seqs) for i in range(len(seq))])
    return PredictionCache.build(pred, gate, seqs, refs, progress=progress)


def _write_report(out: Path, data, model, cfg: KidnapConfig, results: list, summary: dict) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hybridloc.apps.files import save_png, write_json
    from hybridloc.eval.kidnap import config_dict, summary_markdown
    from hybridloc.eval.plots import plot_kidnap_summary
    from hybridloc.io_utils import atomic_write_text

    out.mkdir(parents=True, exist_ok=True)
    write_json(out / "results.json", {"config": config_dict(cfg), "data": str(data),
                                      "model": None if model is None else str(model),
                                      "summary": summary, "trials": results})
    md = summary_markdown(summary, cfg, title=f"Kidnapping recovery: {Path(data).name}")
    atomic_write_text(out / "summary.md", md)
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    plot_kidnap_summary(a, b, summary)
    save_png(fig, out / "summary.png")
    plt.close(fig)
    return md


def kidnap(data, out, *, model=None, split: str = "test", map_path=None, config=None, mc_samples: int = 32,
           workers: int = 2, backend: str = "process", progress: bool = True, runtime: str = "torch",
           **settings) -> KidnapReport:
    """Run the kidnapping experiment on ``split`` of dataset ``data`` and write the report to ``out``.

    Args:
        model: trained run folder (needed by the network methods); config: a config file
            (:mod:`hybridloc.schema`; None: configs/hybrid/default.yaml); mc_samples: T, MC-dropout samples
            per frame; workers / backend: see :func:`hybridloc.eval.backends.run_tasks`; runtime: the network's
            runtime, ``torch`` or ``onnx`` (RUN/model.onnx, :mod:`hybridloc.net.runtime`).
        settings: any :class:`~hybridloc.eval.kidnap.KidnapConfig` field except ``mcl``, ``amcl``, ``hybrid``
            (methods, trials, kidnaps_per_trial, segment_s, budget_s, seed, cold_start, ...); the
            dataclass gives the defaults.
    """
    from hybridloc.eval.kidnap import run_experiment, summarize
    from hybridloc.schema import load_config

    if {"mcl", "hybrid", "amcl"} & set(settings):
        raise ConfigError("kidnap(): the 'mcl', 'amcl' and 'hybrid' parameters come from config=")
    seqs, mp = experiment_sequences(data, split, map_path)
    lc = load_config(config)
    cfg = KidnapConfig(**settings, mcl=lc.mcl, hybrid=lc.hybrid, amcl=lc.amcl)
    cache = _prediction_cache(model, seqs, cfg.methods, lc.hybrid.gate.percentile, mc_samples, cfg.seed,
                              progress, runtime)
    results = run_experiment(cfg, mp, seqs, cache, seqs[0].lidar, workers=workers, backend=backend,
                             progress=progress)
    summary = summarize(results, cfg)
    out = Path(out)
    md = _write_report(out, data, model, cfg, results, summary)
    return KidnapReport(cfg, results, summary, md, out)
