"""The one error-statistics API (layer L0: NumPy only; no torch, matplotlib or file formats).

- Errors between poses: :func:`position_errors` (m, Euclidean), :func:`orientation_errors_deg`
  (deg, |atan2-wrapped difference|) and :func:`pose_errors` (both) (DESIGN.md section 4.4).
- Summary of an error array: :func:`error_stats` with the keys ``count``, ``min``, ``median``,
  ``max``, ``mean``, ``rmse`` (every ``metrics.json`` uses them; see docs/metrics.md and
  docs/replay_and_kidnap.md).
- Uncertainty quality: :func:`spearman` (rank correlation), :func:`risk_coverage` / :func:`aurc`
  (Geifman and El-Yaniv, "Selective classification for deep neural networks", NeurIPS 2017),
  :func:`calibration` (share of errors inside 1σ / 2σ).
"""

from __future__ import annotations

import numpy as np

from hybridloc.errors import InputError
from hybridloc.geometry import angle_diff

__all__ = ["position_errors", "orientation_errors_deg", "pose_errors", "error_stats", "STAT_KEYS", "spearman",
           "risk_coverage", "aurc", "calibration", "EXPECTED_2D", "EXPECTED_1D", "as_vector", "same_length"]

STAT_KEYS = ("count", "min", "median", "max", "mean", "rmse")
# fraction of a Gaussian's mass inside 1σ / 2σ: 2-D isotropic with total variance u (‖e‖² / (u/2) ~ χ²₂)
# and 1-D (heading)
EXPECTED_2D = (1 - np.exp(-1.0), 1 - np.exp(-4.0))
EXPECTED_1D = (0.6826894921370859, 0.9544997361036416)


def as_vector(a, name: str) -> np.ndarray:
    """``a`` as a float64 array (N,); InputError naming ``name`` when it is not 1-D."""
    a = np.asarray(a, dtype=np.float64)
    if a.ndim != 1:
        raise InputError(f"{name}: expected a 1-D array, got shape {a.shape}")
    return a


def same_length(**arrays) -> None:
    """InputError listing the lengths when the named arrays differ in length."""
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


def pose_errors(est, gt) -> tuple[np.ndarray, np.ndarray]:
    """Per-step errors between estimates and ground truth, poses (N, 3) (a single pose (3,) is N = 1).

    Returns position error (N,) in m and orientation error (N,) in degrees.
    """
    e = np.asarray(est, dtype=np.float64).reshape(-1, 3)
    g = np.asarray(gt, dtype=np.float64).reshape(-1, 3)
    return position_errors(e, g), orientation_errors_deg(e, g)


def error_stats(err) -> dict:
    """{'count', 'min', 'median', 'max', 'mean', 'rmse'} of the finite values of errors (N,).

    Non-finite entries are left out (and not counted); with none left the statistics are NaN and
    ``count`` is 0.
    """
    e = as_vector(err, "err")
    e = e[np.isfinite(e)]
    if e.size == 0:
        return {"count": 0, "min": float("nan"), "median": float("nan"), "max": float("nan"),
                "mean": float("nan"), "rmse": float("nan")}
    return {"count": int(e.size), "min": float(e.min()), "median": float(np.median(e)), "max": float(e.max()),
            "mean": float(e.mean()), "rmse": float(np.sqrt(np.mean(e**2)))}


def _ranks(a: np.ndarray) -> np.ndarray:
    """Average ranks (N,) of a (N,) (ties share the mean rank), 1-based."""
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
    x, y = as_vector(a, "a"), as_vector(b, "b")
    same_length(a=x, b=y)
    if x.size < 2:
        return float("nan")
    rx, ry = _ranks(x), _ranks(y)
    rx -= rx.mean()
    ry -= ry.mean()
    den = np.sqrt((rx ** 2).sum() * (ry ** 2).sum())
    return float((rx * ry).sum() / den) if den > 0 else float("nan")


def risk_coverage(u, err) -> tuple[np.ndarray, np.ndarray]:
    """Risk–coverage curve: keep the k most certain frames (smallest u (N,)), k = 1..N.

    Returns coverage (N,) = k / N and risk (N,) = mean error of the kept frames. Ties in u are broken by
    the stable order of the input.
    """
    uu, e = as_vector(u, "u"), as_vector(err, "err")
    same_length(u=uu, err=e)
    if uu.size == 0:
        return np.zeros(0), np.zeros(0)
    order = np.argsort(uu, kind="mergesort")
    k = np.arange(1, len(uu) + 1)
    return k / len(uu), np.cumsum(e[order]) / k


def aurc(u, err) -> dict:
    """Area under the risk–coverage curve (mean of the risk over k = 1..N), with references:
    {'aurc', 'oracle' (ranking by the error itself), 'random' (= mean error), 'excess' = aurc − oracle}."""
    _, risk = risk_coverage(u, err)
    e = as_vector(err, "err")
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
    e, v = as_vector(err, "err"), as_vector(var, "var")
    same_length(err=e, var=v)
    if dims not in (1, 2):
        raise InputError(f"calibration: dims must be 1 or 2, got {dims}")
    exp1, exp2 = EXPECTED_2D if dims == 2 else EXPECTED_1D
    sd = np.sqrt(np.maximum(v, 0.0))
    n = max(e.size, 1)
    return {"within_1sigma": float((e <= sd).sum() / n), "within_2sigma": float((e <= 2 * sd).sum() / n),
            "expected_1sigma": float(exp1), "expected_2sigma": float(exp2)}
