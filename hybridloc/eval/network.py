"""Evaluate a trained run on a dataset split (seed paper section 4.2): the experiment behind
``hybridloc evaluate`` (:func:`hybridloc.apps.evaluate.evaluate` writes its files).
:func:`evaluate_run` returns an :class:`EvalResult` with the per-frame arrays and the ``metrics`` dict
(keys in docs/metrics.md); :func:`report_markdown` renders it. Imports torch (through hybridloc.net)."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc import stats
from hybridloc.eval import metrics as M
from hybridloc.net.data import FrameArrays, load_split
from hybridloc.net.predictor import Predictor

__all__ = ["EvalResult", "evaluate_run", "evaluate_arrays", "report_markdown", "table2_markdown"]


@dataclass
class EvalResult:
    """pred (N, 3), gt (N, 3), pos_err (N,) m, ori_err_deg (N,), u (dict of (N,) arrays: u_p, u_q and
    their parts), seq (N,), names, metrics (dict), thresholds {'val_fit': {P: (u_p, u_q)} | None,
    'test_percentile': ...}."""

    pred: np.ndarray
    gt: np.ndarray
    pos_err: np.ndarray
    ori_err_deg: np.ndarray
    u: dict
    seq: np.ndarray
    names: list
    metrics: dict
    thresholds: dict


def _val_thresholds(run_dir) -> tuple[dict, dict] | None:
    p = Path(run_dir) / "gate.json"
    if not p.is_file():
        return None
    th = json.loads(p.read_text())["thresholds"]
    inf = float("inf")
    return ({int(k): (inf if v["u_p"] is None else v["u_p"]) for k, v in th.items()},
            {int(k): (inf if v["u_q"] is None else v["u_q"]) for k, v in th.items()})


def evaluate_arrays(predictor: Predictor, arr: FrameArrays, val_th=None, progress: bool = True,
                    info: dict | None = None) -> EvalResult:
    """Predict every frame of ``arr`` and compute the metrics."""
    t0 = time.perf_counter()
    a = predictor.predict_arrays(arr.images, arr.ranges, progress=progress, resized=True)
    dt = time.perf_counter() - t0
    gt = arr.poses
    pe = stats.position_errors(a["pose"], gt)
    oe = stats.orientation_errors_deg(a["pose"], gt)
    up, uq = a["u_p"], a["u_q"]
    tabs = M.table2_protocols(pe, oe, up, uq, *(val_th or (None, None)))
    met = dict(info or {})
    met.update({"n_frames": int(len(pe)), "mc_samples": predictor.mc_samples, "mode": predictor.mode,
                "sequences": list(arr.names), "table2": tabs})
    sp = {}
    for k in ("u_p", "u_p_epistemic", "u_p_aleatoric"):
        sp[f"{k}_vs_position_error"] = stats.spearman(a[k], pe)
    for k in ("u_q", "u_q_epistemic", "u_q_aleatoric"):
        sp[f"{k}_vs_orientation_error"] = stats.spearman(a[k], oe)
    met["spearman"] = sp
    met["aurc"] = {"position_m": stats.aurc(up, pe), "orientation_deg": stats.aurc(uq, oe)}
    met["calibration"] = {"position": stats.calibration(pe, up, dims=2),
                          "orientation": stats.calibration(np.radians(oe), uq, dims=1)}
    gate = {}
    for proto, t in tabs.items():
        g = {}
        for p in (90, 80, 70):
            g[p] = {"position": M.reduction(t["position"][100], t["position"][p]),
                    "orientation": M.reduction(t["orientation"][100], t["orientation"][p]),
                    "joint_position": M.reduction(t["position"][100], t["joint_position"][p])}
        gate[proto] = g
    met["reduction"] = gate
    ref = gate.get("val_fit", gate["test_percentile"])[70]["position"]
    met["targets"] = {"protocol": "val_fit" if "val_fit" in gate else "test_percentile",
                      "gate70_mean_position_reduction": ref["mean"], "gate70_max_position_reduction": ref["max"],
                      "spearman_u_p": sp["u_p_vs_position_error"],
                      "met_mean_30pct": bool(ref["mean"] >= 0.3), "met_max_30pct": bool(ref["max"] >= 0.3),
                      "met_spearman_0.3": bool(sp["u_p_vs_position_error"] >= 0.3)}
    met["timing"] = {"predict_s_total": dt, "predict_ms_per_frame": 1000 * dt / max(len(pe), 1)}
    th = {"test_percentile": {p: (M.percentile_thresholds(up)[p], M.percentile_thresholds(uq)[p])
                              for p in M.PERCENTILES},
          "val_fit": None if val_th is None else {p: (val_th[0][p], val_th[1][p]) for p in val_th[0]}}
    met["thresholds"] = {k: (None if v is None else {p: {"u_p": x, "u_q": y} for p, (x, y) in v.items()})
                         for k, v in th.items()}
    u = {k: a[k] for k in ("u_p", "u_q", "u_p_epistemic", "u_p_aleatoric", "u_q_epistemic", "u_q_aleatoric")}
    return EvalResult(a["pose"], gt, pe, oe, u, arr.seq, list(arr.names), met, th)


def evaluate_run(run_dir, data, split: str = "test", mc_samples: int = 32, seed: int = 0,
                 progress: bool = True) -> EvalResult:
    """Load RUN, predict the ``split`` of dataset ``data`` and compute every metric."""
    pred = Predictor.load(run_dir, mc_samples=mc_samples, seed=seed)
    arr = load_split(data, split, pred.params.model, progress=progress)
    if arr.lidar.num_beams != pred.lidar.num_beams:
        from hybridloc.errors import InputError

        raise InputError(f"{data}: scans have {arr.lidar.num_beams} beams, the network was trained on "
                         f"{pred.lidar.num_beams}")
    return evaluate_arrays(pred, arr, _val_thresholds(run_dir), progress,
                           info={"run": str(run_dir), "dataset": str(data), "split": split})


def _fmt(v, nd=3):
    return "–" if v is None or (isinstance(v, float) and not np.isfinite(v)) else f"{v:.{nd}f}"


def table2_markdown(t: dict) -> str:
    """One protocol's Table 2 as Markdown (position rows by u_p, orientation rows by u_q)."""
    ps = sorted(t["position"], key=int, reverse=True)
    lines = ["| | | " + " | ".join(f"{p}% th." for p in ps) + " |", "|---|---|" + "---|" * len(ps)]
    for key, label, nd in (("position", "Position (m)", 3), ("orientation", "Orientation (°)", 3)):
        for stat in ("min", "median", "max", "mean"):
            vals = " | ".join(_fmt(t[key][p][stat], nd) for p in ps)
            name = f"**{stat.capitalize()}**" if stat == "mean" else stat.capitalize()
            lines.append(f"| {label if stat == 'min' else ''} | {name} | {vals} |")
        lines.append("| | kept | " + " | ".join(f"{t[key][p]['count']} ({100 * t[key][p]['kept_share']:.0f}%)"
                                                 for p in ps) + " |")
    lines.append("| Joint gate | pos. mean (m) | " + " | ".join(
        f"{_fmt(t['joint_position'][p]['mean'])} ({t['joint_position'][p]['count']})" for p in ps) + " |")
    return "\n".join(lines)


def report_markdown(res: EvalResult, figures: list[str] | None = None) -> str:
    """The report.md of an evaluation: Table 2 for each protocol, uncertainty quality, targets, figures."""
    m = res.metrics
    out = [f"# Network evaluation: {m.get('run', '')}", "",
           f"dataset `{m.get('dataset', '')}`, split `{m.get('split', '')}`, {m['n_frames']} frames, "
           f"mode `{m['mode']}`, T = {m['mc_samples']} MC-dropout samples, "
           f"{m['timing']['predict_ms_per_frame']:.2f} ms/frame (batched).", ""]
    for proto, title in (("val_fit", "Thresholds fitted on validation (deployable, RUN/gate.json)"),
                         ("test_percentile", "Thresholds = percentiles of this split (seed paper's protocol)")):
        if proto in m["table2"]:
            out += [f"## Table 2 — {title}", "", table2_markdown(m["table2"][proto]), ""]
    sp = m["spearman"]
    out += ["## Uncertainty quality", "", "| quantity | position | orientation |", "|---|---|---|",
            f"| Spearman (total) | {_fmt(sp['u_p_vs_position_error'])} | {_fmt(sp['u_q_vs_orientation_error'])} |",
            f"| Spearman (epistemic) | {_fmt(sp['u_p_epistemic_vs_position_error'])} | "
            f"{_fmt(sp['u_q_epistemic_vs_orientation_error'])} |",
            f"| Spearman (aleatoric) | {_fmt(sp['u_p_aleatoric_vs_position_error'])} | "
            f"{_fmt(sp['u_q_aleatoric_vs_orientation_error'])} |"]
    a = m["aurc"]
    out.append(f"| AURC (oracle / random) | {_fmt(a['position_m']['aurc'])} m ({_fmt(a['position_m']['oracle'])}"
               f" / {_fmt(a['position_m']['random'])}) | {_fmt(a['orientation_deg']['aurc'])}° "
               f"({_fmt(a['orientation_deg']['oracle'])} / {_fmt(a['orientation_deg']['random'])}) |")
    c = m["calibration"]
    for s in ("1sigma", "2sigma"):
        out.append(f"| within {s[0]}σ (Gaussian: pos {c['position'][f'expected_{s}']:.3f}, ori "
                   f"{c['orientation'][f'expected_{s}']:.3f}) | {c['position'][f'within_{s}']:.3f} | "
                   f"{c['orientation'][f'within_{s}']:.3f} |")
    t = m["targets"]

    def pct(v):
        return f"{100 * v:.1f} %" if v is not None and np.isfinite(v) else "n/a (no frame kept)"

    out += ["", "## Targets (70 % gate, " + t["protocol"] + ")", "",
            f"- mean position error lowered by {pct(t['gate70_mean_position_reduction'])} "
            f"(target ≥ 30 %: {'met' if t['met_mean_30pct'] else 'missed'})",
            f"- max position error lowered by {pct(t['gate70_max_position_reduction'])} "
            f"(target ≥ 30 %: {'met' if t['met_max_30pct'] else 'missed'})",
            f"- Spearman(u_p, position error) = {t['spearman_u_p']:.3f} "
            f"(target ≥ 0.3: {'met' if t['met_spearman_0.3'] else 'missed'})", ""]
    if figures:
        out += ["## Figures", ""] + [f"![{f}]({f})" for f in figures] + [""]
    return "\n".join(out)
