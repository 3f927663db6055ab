"""Metrics of the network evaluation (pure NumPy; nothing here imports torch or matplotlib).

- Errors: :func:`position_errors` (m, Euclidean), :func:`orientation_errors_deg` (deg, |atan2-wrapped
  difference|).
- The seed paper's Table 2: :func:`table2` gives min / median / max / mean error and the number kept
  at each percentile threshold; position rows are filtered by u_p, orientation rows by u_q (as the
  paper's Fig. 6 does), and a ``joint`` block keeps frames passing both (the online gate).
  :func:`table2_protocols` runs it with thresholds fitted on validation (``val_fit``, deployable) and
  with percentiles of the evaluated set itself (``test_percentile``, the paper's protocol).
- Uncertainty quality: :func:`spearman`, :func:`risk_coverage` / :func:`aurc`, :func:`calibration`.
Keys of the dicts are documented in docs/metrics.md.
"""

from __future__ import annotations

import numpy as np

from hybridloc.errors import InputError
from hybridloc.geometry import angle_diff

__all__ = ["position_errors", "orientation_errors_deg", "error_summary", "table2", "table2_protocols",
           "spearman", "risk_coverage", "aurc", "calibration", "reduction", "percentile_thresholds",
           "threshold_bands"]

PERCENTILES = (100, 90, 80, 70)
# fraction of a Gaussian's mass inside 1σ / 2σ: 2-D isotropic with total variance u (‖e‖² / (u/2) ~ χ²₂)
# and 1-D (heading)
EXPECTED_2D = (1 - np.exp(-1.0), 1 - np.exp(-4.0))
EXPECTED_1D = (0.6826894921370859, 0.9544997361036416)


def _vec(a, name: str) -> np.ndarray:
    a = np.asarray(a, dtype=np.float64)
    if a.ndim != 1:
        raise InputError(f"{name}: expected a 1-D array, got shape {a.shape}")
    return a


def _same_len(**arrays):
    n = {k: len(v) for k, v in arrays.items()}
    if len(set(n.values())) > 1:
        raise InputError(f"arrays of different lengths: {n}")


def position_errors(pred, gt) -> np.ndarray:
    """Euclidean position error (N,) in m between poses (N, 3) or positions (N, 2)."""
    p, g = np.asarray(pred, dtype=np.float64), np.asarray(gt, dtype=np.float64)
    if p.ndim != 2 or g.ndim != 2 or p.shape[0] != g.shape[0] or p.shape[1] < 2 or g.shape[1] < 2:
        raise InputError(f"position_errors: expected (N, 2|3) arrays of equal N, got {p.shape} and {g.shape}")
    return np.hypot(p[:, 0] - g[:, 0], p[:, 1] - g[:, 1])


def orientation_errors_deg(pred, gt) -> np.ndarray:
    """|θ_pred − θ_gt| wrapped to [0, 180] degrees, (N,), from poses (N, 3)."""
    p, g = np.asarray(pred, dtype=np.float64), np.asarray(gt, dtype=np.float64)
    if p.ndim != 2 or g.ndim != 2 or p.shape != g.shape or p.shape[1] != 3:
        raise InputError(f"orientation_errors_deg: expected two (N, 3) arrays, got {p.shape} and {g.shape}")
    return np.degrees(np.abs(angle_diff(p[:, 2], g[:, 2])))


def error_summary(err) -> dict:
    """{'n', 'min', 'median', 'max', 'mean'} of errors (N,); NaN statistics when N = 0."""
    e = _vec(err, "err")
    if e.size == 0:
        return {"n": 0, "min": float("nan"), "median": float("nan"), "max": float("nan"), "mean": float("nan")}
    return {"n": int(e.size), "min": float(e.min()), "median": float(np.median(e)), "max": float(e.max()),
            "mean": float(e.mean())}


def percentile_thresholds(u, percentiles=PERCENTILES) -> dict:
    """{P: P-th percentile of u (linear interpolation)}; P = 100 gives inf (keep all)."""
    u = _vec(u, "u")
    if u.size == 0 or not np.all(np.isfinite(u)):
        raise InputError("percentile_thresholds: expected a non-empty finite array")
    return {int(p): (float("inf") if p >= 100 else float(np.percentile(u, p))) for p in percentiles}


def table2(pos_err, ori_err_deg, u_p, u_q, th_p: dict, th_q: dict) -> dict:
    """Table 2 at the given thresholds.

    Args: errors and uncertainties (N,); th_p / th_q: {P: threshold} (inf = keep all).
    Returns {'position': {P: summary}, 'orientation': {P: summary}, 'joint_position': {P: summary},
    'joint_orientation': {P: summary}} where each summary is error_summary plus 'kept_share' and
    'threshold'. Position rows keep u_p <= th_p[P]; orientation rows u_q <= th_q[P]; joint rows both.
    """
    pe, oe, up, uq = (_vec(a, n) for a, n in ((pos_err, "pos_err"), (ori_err_deg, "ori_err"), (u_p, "u_p"),
                                            (u_q, "u_q")))
    _same_len(pos_err=pe, ori_err=oe, u_p=up, u_q=uq)
    n = max(len(pe), 1)
    out = {"position": {}, "orientation": {}, "joint_position": {}, "joint_orientation": {}}
    for p in sorted(th_p, reverse=True):
        kp, kq = up <= th_p[p], uq <= th_q[p]
        kj = kp & kq
        for key, err, keep, th in (("position", pe, kp, th_p[p]), ("orientation", oe, kq, th_q[p]),
                                   ("joint_position", pe, kj, None), ("joint_orientation", oe, kj, None)):
            s = error_summary(err[keep])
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


def _ranks(a: np.ndarray) -> np.ndarray:
    """Average ranks (ties share the mean rank), 1-based."""
    order = np.argsort(a, kind="mergesort")
    s = a[order]
    r = np.empty(len(a))
    i = 0
    while i < len(a):
        j = i
        while j + 1 < len(a) and s[j + 1] == s[i]:
            j += 1
        r[order[i:j + 1]] = 0.5 * (i + j) + 1
        i = j + 1
    return r


def spearman(a, b) -> float:
    """Spearman rank correlation of a and b (N,) (average ranks for ties); NaN if either is constant or N < 2."""
    x, y = _vec(a, "a"), _vec(b, "b")
    _same_len(a=x, b=y)
    if x.size < 2:
        return float("nan")
    rx, ry = _ranks(x), _ranks(y)
    rx -= rx.mean()
    ry -= ry.mean()
    den = np.sqrt((rx ** 2).sum() * (ry ** 2).sum())
    return float((rx * ry).sum() / den) if den > 0 else float("nan")


def risk_coverage(u, err) -> tuple[np.ndarray, np.ndarray]:
    """Risk–coverage curve: keep the k most certain frames (smallest u), k = 1..N.

    Returns coverage (N,) = k / N and risk (N,) = mean error of the kept frames. Ties in u are broken by
    the stable order of the input.
    """
    uu, e = _vec(u, "u"), _vec(err, "err")
    _same_len(u=uu, err=e)
    if uu.size == 0:
        return np.zeros(0), np.zeros(0)
    order = np.argsort(uu, kind="mergesort")
    k = np.arange(1, len(uu) + 1)
    return k / len(uu), np.cumsum(e[order]) / k


def aurc(u, err) -> dict:
    """Area under the risk–coverage curve (mean of the risk over k = 1..N), with references:
    {'aurc', 'oracle' (ranking by the error itself), 'random' (= mean error), 'excess' = aurc − oracle}."""
    _, risk = risk_coverage(u, err)
    e = _vec(err, "err")
    if e.size == 0:
        return {"aurc": float("nan"), "oracle": float("nan"), "random": float("nan"), "excess": float("nan")}
    _, orisk = risk_coverage(e, e)
    a, o = float(risk.mean()), float(orisk.mean())
    return {"aurc": a, "oracle": o, "random": float(e.mean()), "excess": a - o}


def calibration(err, var, dims: int) -> dict:
    """Share of errors inside 1σ and 2σ, σ = sqrt(var).

    err (N,) is ‖e‖ (position, m, with var = u_p in m², dims = 2) or |δθ| (rad, var = u_q ≈ rad², dims = 1).
    Returns {'within_1sigma', 'within_2sigma', 'expected_1sigma', 'expected_2sigma'}; the expected
    values are those of a Gaussian (2-D isotropic with total variance var: 0.632 / 0.982; 1-D: 0.683 / 0.954).
    """
    e, v = _vec(err, "err"), _vec(var, "var")
    _same_len(err=e, var=v)
    if dims not in (1, 2):
        raise InputError(f"calibration: dims must be 1 or 2, got {dims}")
    exp1, exp2 = EXPECTED_2D if dims == 2 else EXPECTED_1D
    sd = np.sqrt(np.maximum(v, 0.0))
    n = max(e.size, 1)
    return {"within_1sigma": float((e <= sd).sum() / n), "within_2sigma": float((e <= 2 * sd).sum() / n),
            "expected_1sigma": float(exp1), "expected_2sigma": float(exp2)}


def reduction(full: dict, gated: dict) -> dict:
    """Relative reductions (0.3 = 30 % lower) of mean and max from summary ``full`` to ``gated``."""
    def rel(a, b):
        return float((a - b) / a) if a and np.isfinite(a) and np.isfinite(b) else float("nan")

    return {"mean": rel(full["mean"], gated["mean"]), "max": rel(full["max"], gated["max"]),
            "median": rel(full["median"], gated["median"])}


def threshold_bands(u, thresholds: dict) -> np.ndarray:
    """Band index (N,) of each u against sorted finite thresholds {P: th}: 0 = below the smallest
    threshold (kept at every level), …, len(finite thresholds) = above the largest (rejected first)."""
    uu = _vec(u, "u")
    ths = sorted(float(t) for t in thresholds.values() if np.isfinite(t))
    return np.searchsorted(np.asarray(ths), uu, side="left").astype(np.int64)
