"""Evaluate a trained run on a dataset split (seed paper section 4.2): the experiment behind
``hybridloc evaluate`` (:func:`hybridloc.apps.evaluate.evaluate` writes its files).
:func:`evaluate_run` returns an :class:`EvalResult` with the per-frame arrays and the ``metrics`` dict
(keys in docs/metrics.md); :func:`report_markdown` renders it. Imports torch (through hybridloc.net).

Table 2 and every metric of docs/metrics.md are on the top-weight mode of each frame (for K = 1, the
network's one pose, as before issue 16). :func:`mode_metrics` adds the mixture's own (keys under
``modes`` in metrics.json, docs/network_modes.md): best-of-K position error, the share of frames
whose truth lies within 2σ of an accepted mode, and the number of accepted modes per frame."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc import stats
from hybridloc.errors import InputError
from hybridloc.eval import metrics as M
from hybridloc.geometry import angle_diff
from hybridloc.net.data import FrameArrays, load_split
from hybridloc.net.gate import DEFAULT_WEIGHT_FLOOR, Gate
from hybridloc.net.mixture import mode_spread, usage_entropy_np, weight_entropy
from hybridloc.net.predictor import Predictor

__all__ = ["EvalResult", "evaluate_run", "evaluate_arrays", "report_markdown", "table2_markdown", "mode_metrics",
           "mode_errors", "modes_markdown", "aliased_frames", "MODE_KEYS"]

#: the per-mode arrays of Predictor.predict_arrays kept in EvalResult.modes
MODE_KEYS = ("mode_pose", "mode_u_p", "mode_u_q", "mode_weight", "top_mode")


@dataclass
class EvalResult:
    """pred (N, 3), gt (N, 3), pos_err (N,) m, ori_err_deg (N,), u (dict of (N,) arrays: u_p, u_q and
    their parts), seq (N,), names, metrics (dict), thresholds {'val_fit': {P: (u_p, u_q)} | None,
    'test_percentile': ...}; modes: the per-mode arrays (:data:`MODE_KEYS`: mode_pose (N, K, 3),
    mode_u_p, mode_u_q, mode_weight (N, K), top_mode (N,)) plus ``weight_floor`` and ``protocol`` of the
    gate the mode metrics used; map_path: the map of the split's first sequence (or None)."""

    pred: np.ndarray
    gt: np.ndarray
    pos_err: np.ndarray
    ori_err_deg: np.ndarray
    u: dict
    seq: np.ndarray
    names: list
    metrics: dict
    thresholds: dict
    modes: dict | None = None
    map_path: object = None


def _val_thresholds(run_dir) -> tuple[dict, dict] | None:
    p = Path(run_dir) / "gate.json"
    if not p.is_file():
        return None
    th = json.loads(p.read_text())["thresholds"]
    inf = float("inf")
    return ({int(k): (inf if v["u_p"] is None else v["u_p"]) for k, v in th.items()},
            {int(k): (inf if v["u_q"] is None else v["u_q"]) for k, v in th.items()})


def _val_weight_floor(run_dir) -> float:
    """RUN/gate.json's weight floor (0 for files written before it; the default without a file)."""
    p = Path(run_dir) / "gate.json"
    return float(json.loads(p.read_text()).get("weight_floor", 0.0)) if p.is_file() else DEFAULT_WEIGHT_FLOOR


def mode_errors(mode_pose, gt) -> tuple[np.ndarray, np.ndarray]:
    """Position error (N, K) in m and |heading error| (N, K) in rad of every mode, mode_pose (N, K, 3), gt (N, 3)."""
    mp, g = np.asarray(mode_pose, dtype=np.float64), np.asarray(gt, dtype=np.float64)
    if mp.ndim != 3 or mp.shape[2] != 3 or g.shape != (mp.shape[0], 3):
        raise InputError(f"mode_errors: expected mode_pose (N, K, 3) and gt (N, 3), got {mp.shape}, {g.shape}")
    pe = np.hypot(mp[..., 0] - g[:, None, 0], mp[..., 1] - g[:, None, 1])
    return pe, np.abs(angle_diff(mp[..., 2], g[:, None, 2]))


def mode_metrics(a: dict, gt, thresholds: dict, weight_floor: float) -> dict:
    """The mixture's metrics (docs/network_modes.md) of predict_arrays output ``a`` against gt (N, 3).

    thresholds {P: (u_p_max m², u_q_max)}: the gate of each percentile, with the mixture-weight floor.
    A mode is "near the truth" when its position error <= 2 sqrt(u_p,k) and its heading error <= 2 sqrt(u_q,k)
    (the 2σ of stats.calibration); ``position_only`` drops the heading condition.
    """
    pose, w = np.asarray(a["mode_pose"]), np.asarray(a["mode_weight"])
    k = pose.shape[1]
    pe, he = mode_errors(pose, gt)
    sd_p, sd_q = np.sqrt(np.maximum(a["mode_u_p"], 0.0)), np.sqrt(np.maximum(a["mode_u_q"], 0.0))
    near_p = pe <= 2 * sd_p
    near = near_p & (he <= 2 * sd_q)
    with np.errstate(invalid="ignore"):
        best = np.where(np.isfinite(pe), pe, np.inf).min(1)
    best[~np.isfinite(best)] = np.nan
    out = {"K": int(k), "weight_floor": float(weight_floor), "best_of_k_position": stats.error_stats(best),
           "weight_entropy_mean": float(np.nanmean(weight_entropy(w))), "usage_entropy": usage_entropy_np(w),
           "mode_spread_m_mean": float(np.nanmean(mode_spread(pose[..., :2]))), "gate": {}}
    n = max(len(best), 1)
    for p, (tp, tq) in sorted(thresholds.items(), reverse=True):
        acc = Gate(tp, tq, int(p), weight_floor).accept_mode_arrays(a["mode_u_p"], a["mode_u_q"], w)
        n_acc = acc.sum(1)
        gated = n_acc > 0
        hit, hit_p = (acc & near).any(1), (acc & near_p).any(1)
        g = max(int(gated.sum()), 1)
        acc_err = np.where(acc, pe, np.inf).min(1)
        out["gate"][p] = {
            "gated_frames": int(gated.sum()), "gated_share": float(gated.sum() / n),
            "truth_within_2sigma_gated": float(hit[gated].sum() / g) if gated.any() else float("nan"),
            "truth_within_2sigma_all": float(hit.sum() / n),
            "position_only_within_2sigma_gated": float(hit_p[gated].sum() / g) if gated.any() else float("nan"),
            "accepted_modes_mean": float(n_acc.mean()) if n_acc.size else float("nan"),
            "accepted_modes_histogram": {int(j): int((n_acc == j).sum()) for j in range(k + 1)},
            "best_accepted_position": stats.error_stats(acc_err[gated])}
    return out


def aliased_frames(mode_pose, accepted, pos_err, n: int = 6, min_gap: int = 25) -> tuple[np.ndarray, str]:
    """Up to ``n`` frame indices for the modes figure, sorted, at least ``min_gap`` frames apart: the frames
    with the largest distance between two of their accepted modes (the network saying "here or there": an
    aliased place); when no frame has two accepted modes apart (always for K = 1), those with the largest
    top-mode error ``pos_err``. mode_pose (N, K, 3), accepted (N, K) bool, pos_err (N,) m.
    Returns (indices, the criterion used: 'mode disagreement' or 'top-mode error').
    """
    mp, acc, e = np.asarray(mode_pose, dtype=np.float64), np.asarray(accepted, bool), np.asarray(pos_err)
    if mp.ndim != 3 or acc.shape != mp.shape[:2] or e.shape != (mp.shape[0],):
        raise InputError(f"aliased_frames: expected (N, K, 3), (N, K), (N,), got {mp.shape}, {acc.shape}, {e.shape}")
    both = acc[:, :, None] & acc[:, None, :] & np.all(np.isfinite(mp), axis=2)[:, :, None]
    d = np.sqrt(((mp[:, :, None, :2] - mp[:, None, :, :2]) ** 2).sum(-1))
    score = np.where(both & np.isfinite(d), d, 0.0).max(axis=(1, 2), initial=0.0)
    why = "mode disagreement"
    if not np.any(score > 0):
        score, why = np.nan_to_num(e, nan=0.0, posinf=0.0), "top-mode error"
    picked: list[int] = []
    for i in np.argsort(-score, kind="stable"):
        if len(picked) == n or score[i] <= 0:
            break
        if all(abs(int(i) - j) >= min_gap for j in picked):
            picked.append(int(i))
    return np.array(sorted(picked), dtype=np.int64), why


def evaluate_arrays(predictor: Predictor, arr: FrameArrays, val_th=None, progress: bool = True,
                    info: dict | None = None, weight_floor: float = DEFAULT_WEIGHT_FLOOR) -> EvalResult:
    """Predict every frame of ``arr`` and compute the metrics; ``val_th`` ({P: u_p}, {P: u_q}) from gate.json
    and its ``weight_floor`` (the mode metrics use them, or this split's percentiles without val_th)."""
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
                "modes_k": predictor.modes, "sequences": list(arr.names), "table2": tabs})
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
    proto = "val_fit" if th["val_fit"] is not None else "test_percentile"
    floor = weight_floor if th["val_fit"] is not None else DEFAULT_WEIGHT_FLOOR
    met["modes"] = dict(mode_metrics(a, gt, th[proto], floor), protocol=proto)
    u = {k: a[k] for k in ("u_p", "u_q", "u_p_epistemic", "u_p_aleatoric", "u_q_epistemic", "u_q_aleatoric")}
    modes = dict({k: a[k] for k in MODE_KEYS}, weight_floor=floor, protocol=proto)
    return EvalResult(a["pose"], gt, pe, oe, u, arr.seq, list(arr.names), met, th, modes, arr.map_path)


def evaluate_run(run_dir, data, split: str = "test", mc_samples: int = 32, seed: int = 0,
                 progress: bool = True) -> EvalResult:
    """Load RUN, predict the ``split`` of dataset ``data`` and compute every metric."""
    pred = Predictor.load(run_dir, mc_samples=mc_samples, seed=seed)
    arr = load_split(data, split, pred.params.model, progress=progress)
    if arr.lidar.num_beams != pred.lidar.num_beams:
        raise InputError(f"{data}: scans have {arr.lidar.num_beams} beams, the network was trained on "
                         f"{pred.lidar.num_beams}")
    return evaluate_arrays(pred, arr, _val_thresholds(run_dir), progress,
                           info={"run": str(run_dir), "dataset": str(data), "split": split},
                           weight_floor=_val_weight_floor(run_dir))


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
           f"mode `{m['mode']}`, K = {m.get('modes_k', 1)} mixture mode(s), T = {m['mc_samples']} MC-dropout samples, "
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
    out += modes_markdown(m["modes"], m["table2"][m["modes"]["protocol"]]["position"][100]["mean"])
    if figures:
        out += ["## Figures", ""] + [f"![{f}]({f})" for f in figures] + [""]
    return "\n".join(out)


def modes_markdown(mm: dict, top_mean_m: float) -> list[str]:
    """Lines of the report's mixture section from metrics.json's ``modes`` (:func:`mode_metrics`)."""
    b = mm["best_of_k_position"]
    out = [f"## Mixture modes (K = {mm['K']}; gate: {mm['protocol']} thresholds, weight floor "
           f"{mm['weight_floor']:.2f})", "",
           f"- position error of the top-weight mode: mean {_fmt(top_mean_m)} m; best of the K modes: mean "
           f"{_fmt(b['mean'])} m, median {_fmt(b['median'])} m",
           f"- weights: mean per-frame entropy {_fmt(mm['weight_entropy_mean'])} nats, entropy of the mean "
           f"weights {_fmt(mm['usage_entropy'])} nats (log K = {_fmt(float(np.log(mm['K'])))}); mean pairwise "
           f"distance of the mode means {_fmt(mm['mode_spread_m_mean'])} m", "",
           "| gate | gated frames | truth within 2σ of an accepted mode (gated) | (all frames) | "
           "position only (gated) | accepted modes / frame | best accepted mode, mean pos. error (m) |",
           "|---|---|---|---|---|---|---|"]
    for p, g in sorted(mm["gate"].items(), key=lambda kv: -int(kv[0])):
        hist = ", ".join(f"{j}: {c}" for j, c in g["accepted_modes_histogram"].items())
        out.append(f"| {p}% th. | {g['gated_frames']} ({100 * g['gated_share']:.0f}%) | "
                   f"{_fmt(g['truth_within_2sigma_gated'])} | {_fmt(g['truth_within_2sigma_all'])} | "
                   f"{_fmt(g['position_only_within_2sigma_gated'])} | {_fmt(g['accepted_modes_mean'], 2)} ({hist}) | "
                   f"{_fmt(g['best_accepted_position']['mean'])} |")
    return out + [""]
