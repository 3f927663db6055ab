"""``hybridloc evaluate``: the seed paper's evaluation of a trained run (Table 2, Fig. 5, Fig. 6,
uncertainty quality). Writes REPORT/metrics.json, REPORT/report.md and PNGs."""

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


def _save(fig, path):
    from hybridloc.io_utils import atomic_path

    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, bbox_inches="tight", format="png")


def make_figures(res, out, max_traj: int = 4) -> list[str]:
    """Fig. 6 (uncertainty vs error) and Fig. 5 (trajectories per threshold); returns file names."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from hybridloc.eval import metrics as M
    from hybridloc.eval import plots_net as P

    files = []
    proto = "val_fit" if res.thresholds.get("val_fit") else "test_percentile"
    th = res.thresholds[proto]
    fig, axes = plt.subplots(2, 1, figsize=(7, 8))
    for ax, err, u, k, xl, yl in ((axes[0], res.pos_err, res.u["u_p"], 0, "position error (m)", "u_p (m²)"),
                                  (axes[1], res.ori_err_deg, res.u["u_q"], 1, "orientation error (°)", "u_q")):
        t = {p: v[k] for p, v in th.items()}
        key = "position" if k == 0 else "orientation"
        kept = {p: (s["n"], s["kept_share"]) for p, s in res.metrics["table2"][proto][key].items()}
        P.plot_uncertainty_vs_error(ax, err, u, M.threshold_bands(u, t), t, kept, xl, yl)
    axes[0].set_title(f"uncertainty vs error ({proto} thresholds)")
    fig.tight_layout()
    _save(fig, out / "fig6_uncertainty_vs_error.png")
    plt.close(fig)
    files.append("fig6_uncertainty_vs_error.png")

    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    P.plot_risk_coverage(ax[0], *M.risk_coverage(res.u["u_p"], res.pos_err), label="u_p", ylabel="mean pos. error (m)")
    P.plot_risk_coverage(ax[0], *M.risk_coverage(res.pos_err, res.pos_err), label="oracle",
                         ylabel="mean pos. error (m)")
    P.plot_risk_coverage(ax[1], *M.risk_coverage(res.u["u_q"], res.ori_err_deg), label="u_q",
                         ylabel="mean ori. error (°)")
    P.plot_risk_coverage(ax[1], *M.risk_coverage(res.ori_err_deg, res.ori_err_deg), label="oracle",
                         ylabel="mean ori. error (°)")
    fig.tight_layout()
    _save(fig, out / "risk_coverage.png")
    plt.close(fig)
    files.append("risk_coverage.png")

    for si, name in enumerate(res.names[:max_traj]):
        m = res.seq == si
        if not np.any(m):
            continue
        fig, axes = plt.subplots(1, 4, figsize=(16, 4.2))
        for ax, p in zip(axes, (100, 90, 80, 70)):
            tp, tq = th[p]
            keep = (res.u["u_p"][m] <= tp) & (res.u["u_q"][m] <= tq)
            P.plot_threshold_trajectory(ax, res.gt[m, :2], res.pred[m, :2], keep, f"{name}: {p}% th.")
        fig.tight_layout()
        fn = f"fig5_trajectory_{si:02d}_{name}.png"
        _save(fig, out / fn)
        plt.close(fig)
        files.append(fn)
    return files


def cmd_evaluate(args) -> int:
    import json
    from pathlib import Path

    from hybridloc.io_utils import atomic_write_text
    from hybridloc.net.evaluation import evaluate_run, report_markdown, to_jsonable

    res = evaluate_run(args.run, args.data, args.split, args.mc_samples, args.seed, progress=not args.quiet)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    figs = make_figures(res, out, args.max_trajectories)
    atomic_write_text(out / "metrics.json", json.dumps(to_jsonable(res.metrics), indent=2) + "\n")
    atomic_write_text(out / "report.md", report_markdown(res, figs))
    t = res.metrics["targets"]
    full = res.metrics["table2"]["test_percentile"]["position"][100]
    print(f"{res.metrics['n_frames']} frames; mean pos error {full['mean']:.3f} m; "
          f"70% gate ({t['protocol']}): mean -{100 * t['gate70_mean_position_reduction']:.1f} %, "
          f"max -{100 * t['gate70_max_position_reduction']:.1f} %; Spearman(u_p) {t['spearman_u_p']:.3f}")
    print(out / "report.md")
    return 0
