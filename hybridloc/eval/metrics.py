"""The seed paper's Table 2 on top of :mod:`hybridloc.stats` (pure NumPy; nothing here imports torch or matplotlib).

:func:`table2` gives the error statistics (:func:`hybridloc.stats.error_stats`: count / min / median /
max / mean / rmse) and the share kept at each percentile threshold; position rows are filtered by u_p,
orientation rows by u_q (as the paper's Fig. 6 does), and a ``joint`` block keeps frames passing both
(the online gate). :func:`table2_protocols` runs it with thresholds fitted on validation (``val_fit``,
deployable) and with percentiles of the evaluated set itself (``test_percentile``, the paper's
protocol). Keys of the dicts are documented in docs/metrics.md.
"""

from __future__ import annotations

import numpy as np

from hybridloc.errors import InputError
from hybridloc.stats import as_vector, error_stats, same_length

__all__ = ["PERCENTILES", "table2", "table2_protocols", "reduction", "percentile_thresholds", "threshold_bands"]

PERCENTILES = (100, 90, 80, 70)


def percentile_thresholds(u, percentiles=PERCENTILES) -> dict:
    """{P: P-th percentile of u (N,) (linear interpolation)}; P = 100 gives inf (keep all)."""
    u = as_vector(u, "u")
    if u.size == 0 or not np.all(np.isfinite(u)):
        raise InputError("percentile_thresholds: expected a non-empty finite array")
    return {int(p): (float("inf") if p >= 100 else float(np.percentile(u, p))) for p in percentiles}


def table2(pos_err, ori_err_deg, u_p, u_q, th_p: dict, th_q: dict) -> dict:
    """Table 2 at the given thresholds.

    Args: errors and uncertainties (N,); th_p / th_q: {P: threshold} (inf = keep all).
    Returns {'position': {P: summary}, 'orientation': {P: summary}, 'joint_position': {P: summary},
    'joint_orientation': {P: summary}} where each summary is error_stats plus 'kept_share' and
    'threshold'. Position rows keep u_p <= th_p[P]; orientation rows u_q <= th_q[P]; joint rows both.
    """
    pe, oe, up, uq = (as_vector(a, n) for a, n in ((pos_err, "pos_err"), (ori_err_deg, "ori_err"), (u_p, "u_p"),
                                                 (u_q, "u_q")))
    same_length(pos_err=pe, ori_err=oe, u_p=up, u_q=uq)
    n = max(len(pe), 1)
    out = {"position": {}, "orientation": {}, "joint_position": {}, "joint_orientation": {}}
    for p in sorted(th_p, reverse=True):
        kp, kq = up <= th_p[p], uq <= th_q[p]
        kj = kp & kq
        for key, err, keep, th in (("position", pe, kp, th_p[p]), ("orientation", oe, kq, th_q[p]),
                                   ("joint_position", pe, kj, None), ("joint_orientation", oe, kj, None)):
            s = error_stats(err[keep])
            s["kept_share"] = float(keep.sum() / n)
            if th is not None:
                s["threshold"] = None if not np.isfinite(th) else float(th)
            out[key][int(p)] = s
    return out


def table2_protocols(pos_err, ori_err_deg, u_p, u_q, val_th_p: dict | None, val_th_q: dict | None,
                     percentiles=PERCENTILES) -> dict:
    """{'val_fit': table2 with validation thresholds (omitted if None), 'test_percentile': table2 with
    percentiles of these u_p / u_q (the seed paper's protocol)}."""
    out = {}
    if val_th_p is not None and val_th_q is not None:
        out["val_fit"] = table2(pos_err, ori_err_deg, u_p, u_q, val_th_p, val_th_q)
    out["test_percentile"] = table2(pos_err, ori_err_deg, u_p, u_q, percentile_thresholds(u_p, percentiles),
                                    percentile_thresholds(u_q, percentiles))
    return out


def reduction(full: dict, gated: dict) -> dict:
    """Relative reductions (0.3 = 30 % lower) of mean, max and median from summary ``full`` to ``gated``."""
    def rel(a, b):
        return float((a - b) / a) if a and np.isfinite(a) and np.isfinite(b) else float("nan")

    return {"mean": rel(full["mean"], gated["mean"]), "max": rel(full["max"], gated["max"]),
            "median": rel(full["median"], gated["median"])}


def threshold_bands(u, thresholds: dict) -> np.ndarray:
    """Band index (N,) of each u (N,) against sorted finite thresholds {P: th}: 0 = below the smallest
    threshold (kept at every level), …, len(finite thresholds) = above the largest (rejected first)."""
    uu = as_vector(u, "u")
    ths = sorted(float(t) for t in thresholds.values() if np.isfinite(t))
    return np.searchsorted(np.asarray(ths), uu, side="left").astype(np.int64)
