"""What ``hybridloc evaluate`` runs: the seed paper's evaluation of a trained run (Table 2, Fig. 5, Fig. 6,
uncertainty quality) written to a report folder.

Writes to ``out``: ``metrics.json`` (keys in docs/metrics.md and, under ``modes``, docs/network_modes.md;
non-finite numbers as ``null``), ``report.md``, ``fig6_uncertainty_vs_error.png``, ``risk_coverage.png``,
``fig5_trajectory_<k>_<sequence>.png`` per sequence (at most ``max_trajectories``) and
``modes_on_map.png`` (the mixture's modes over the map at the most aliased frames, 70 % gate).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

__all__ = ["EvaluationReport", "evaluate", "write_figures"]


@dataclass
class EvaluationReport:
    """What :func:`evaluate` returns: the evaluation (:class:`hybridloc.eval.network.EvalResult`), the
    figure file names written, and the report folder."""

    result: object
    figures: list
    out: Path

    def summary_line(self) -> str:
        """One line: frames, mean position error, the 70 % gate's reductions and Spearman(u_p)."""
        m = self.result.metrics
        t = m["targets"]
        full = m["table2"]["test_percentile"]["position"][100]
        return (f"{m['n_frames']} frames; mean pos error {full['mean']:.3f} m; "
                f"70% gate ({t['protocol']}): mean -{100 * t['gate70_mean_position_reduction']:.1f} %, "
                f"max -{100 * t['gate70_max_position_reduction']:.1f} %; Spearman(u_p) {t['spearman_u_p']:.3f}")


def _fig6(res, proto: str, th: dict):
    import matplotlib.pyplot as plt

    from hybridloc.eval import metrics as M
    from hybridloc.eval import plots_net as P

    fig, axes = plt.subplots(2, 1, figsize=(7, 8))
    for ax, err, u, k, xl, yl in ((axes[0], res.pos_err, res.u["u_p"], 0, "position error (m)", "u_p (m²)"),
                                  (axes[1], res.ori_err_deg, res.u["u_q"], 1, "orientation error (°)", "u_q")):
        t = {p: v[k] for p, v in th.items()}
        key = "position" if k == 0 else "orientation"
        kept = {p: (s["count"], s["kept_share"]) for p, s in res.metrics["table2"][proto][key].items()}
        P.plot_uncertainty_vs_error(ax, err, u, M.threshold_bands(u, t), t, kept, xl, yl)
    axes[0].set_title(f"uncertainty vs error ({proto} thresholds)")
    fig.tight_layout()
    return fig


def _risk_coverage(res):
    import matplotlib.pyplot as plt

    from hybridloc.eval import plots_net as P
    from hybridloc.stats import risk_coverage

    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    for a, err, u, label, ylabel in ((ax[0], res.pos_err, res.u["u_p"], "u_p", "mean pos. error (m)"),
                                     (ax[1], res.ori_err_deg, res.u["u_q"], "u_q", "mean ori. error (°)")):
        P.plot_risk_coverage(a, *risk_coverage(u, err), label=label, ylabel=ylabel)
        P.plot_risk_coverage(a, *risk_coverage(err, err), label="oracle", ylabel=ylabel)
    fig.tight_layout()
    return fig


def _fig5(res, th: dict, si: int, name: str):
    import matplotlib.pyplot as plt

    from hybridloc.eval import plots_net as P

    m = res.seq == si
    fig, axes = plt.subplots(1, 4, figsize=(16, 4.2))
    for ax, p in zip(axes, (100, 90, 80, 70)):
        tp, tq = th[p]
        keep = (res.u["u_p"][m] <= tp) & (res.u["u_q"][m] <= tq)
        P.plot_threshold_trajectory(ax, res.gt[m, :2], res.pred[m, :2], keep, f"{name}: {p}% th.")
    fig.tight_layout()
    return fig


def _accepted_modes(res, percentile: int = 70):
    """(N, K) bool: modes accepted by the gate the mode metrics used, at ``percentile`` (or the strictest)."""
    from hybridloc.net.gate import Gate

    th = res.thresholds[res.modes["protocol"]]
    p = percentile if percentile in th else min(th)
    tp, tq = th[p]
    md = res.modes
    return Gate(tp, tq, int(p), md["weight_floor"]).accept_mode_arrays(md["mode_u_p"], md["mode_u_q"],
                                                                        md["mode_weight"]), p


def _fig_modes(res, grid, n: int = 6, margin_m: float = 3.0):
    import matplotlib.pyplot as plt
    import numpy as np

    from hybridloc.eval import plots_net as P
    from hybridloc.eval.network import aliased_frames

    md = res.modes
    acc, p = _accepted_modes(res)
    frames, why = aliased_frames(md["mode_pose"], acc, res.pos_err, n)
    cols = 3
    rows = max(1, -(-len(frames) // cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.5 * cols, 4.2 * rows), squeeze=False)
    for ax in axes.flat[len(frames):]:
        ax.axis("off")
    for ax, i in zip(axes.flat, frames):
        mp = md["mode_pose"][i]
        r = 2 * np.sqrt(np.maximum(md["mode_u_p"][i], 0.0))
        P.plot_modes_on_map(ax, grid, res.gt[i], mp, r, md["mode_weight"][i], acc[i],
                            f"frame {i} ({res.names[res.seq[i]]}): top error {res.pos_err[i]:.2f} m, "
                            f"{int(acc[i].sum())} accepted ({p}%)")
        pts = np.vstack([res.gt[i, :2][None], mp[np.all(np.isfinite(mp), axis=1), :2]])
        lo, hi = pts.min(0) - margin_m, pts.max(0) + margin_m
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
    what = ("the frames where accepted modes lie farthest apart" if why == "mode disagreement"
            else "the frames of largest top-mode error (no two accepted modes apart)")
    fig.suptitle(f"mixture modes (K = {md['mode_pose'].shape[1]}) at {what}; green accepted, red rejected; "
                 "circles: 2σ = 2 sqrt(u_p)", fontsize=9)
    fig.tight_layout()
    return fig


def write_figures(res, out, max_trajectories: int = 4) -> list[str]:
    """Fig. 6 (uncertainty vs error), the risk-coverage curves, Fig. 5 (trajectories per threshold) and the
    modes over the map into ``out``; returns the file names."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from hybridloc.apps.files import save_png

    out = Path(out)
    proto = "val_fit" if res.thresholds.get("val_fit") else "test_percentile"
    th = res.thresholds[proto]
    figs = [("fig6_uncertainty_vs_error.png", _fig6(res, proto, th)), ("risk_coverage.png", _risk_coverage(res))]
    for fn, fig in figs:
        save_png(fig, out / fn)
        plt.close(fig)
    files = [fn for fn, _ in figs]
    for si, name in enumerate(res.names[:max_trajectories]):
        if not np.any(res.seq == si):
            continue
        fn = f"fig5_trajectory_{si:02d}_{name}.png"
        fig = _fig5(res, th, si, name)
        save_png(fig, out / fn)
        plt.close(fig)
        files.append(fn)
    if res.modes is not None and len(res.pos_err):
        grid = None
        if res.map_path is not None:
            from hybridloc.grid import load_map

            grid = load_map(res.map_path)
        fig = _fig_modes(res, grid)
        save_png(fig, out / "modes_on_map.png")
        plt.close(fig)
        files.append("modes_on_map.png")
    return files


def evaluate(run, data, out, split: str = "test", mc_samples: int = 32, seed: int = 0, max_trajectories: int = 4,
             progress: bool = True) -> EvaluationReport:
    """Evaluate trained run folder ``run`` on ``split`` of dataset ``data``; write the report to ``out``."""
    import json

    from hybridloc.apps.files import to_strict_json
    from hybridloc.eval.network import evaluate_run, report_markdown
    from hybridloc.io_utils import atomic_write_text

    res = evaluate_run(run, data, split, mc_samples, seed, progress=progress)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    figs = write_figures(res, out, max_trajectories)
    atomic_write_text(out / "metrics.json", json.dumps(to_strict_json(res.metrics), indent=2) + "\n")
    atomic_write_text(out / "report.md", report_markdown(res, figs))
    return EvaluationReport(res, figs, out)
