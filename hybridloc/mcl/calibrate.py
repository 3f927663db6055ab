"""Fitting the MCL's models to a robot from a sequence with ground truth (what ``hybridloc calibrate`` runs).

* :func:`fit_motion_noise`: alpha1..alpha4 of the odometry motion model (PR table 5.6, with the
  ``noise_step`` form of :func:`hybridloc.mcl.motion.motion_noise_std`) by maximum likelihood of the
  odometry increments against the ground-truth motion over the steps the filter takes (the odometry
  between updates): odometry = truth + noise whose spread grows with the true step, the generative
  story of wheel odometry (the filter then applies the same alphas to the odometry's own steps, the
  usual approximation). Standard errors from the observed information (numerical Hessian).
* :func:`fit_range_noise`: the range noise of the LiDAR, σ(r) = σ0 + σ1·r, from the residuals of the
  measured ranges against ranges ray-cast on the map at the ground-truth poses (a Gaussian hit term
  mixed with uniform outliers, fitted per range bin by EM, then a weighted line through the bins).
* :func:`fit_likelihood_field`: the likelihood field's z_hit / z_rand and sigma_hit from the distances
  of the scan endpoints to the nearest obstacle at the ground-truth poses (EM of a half-normal hit term
  mixed with a uniform term over [0, max_distance]), and the tempering's correlation length from how
  far along a scan the range residuals of neighbouring beams stay correlated.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from hybridloc.errors import InputError
from hybridloc.geometry import angle_diff, compose
from hybridloc.mcl.motion import odometry_delta
from hybridloc.mcl.params import MotionParams
from hybridloc.sensors import LidarSpec, valid_returns

__all__ = ["FitResult", "update_steps", "motion_residuals", "fit_motion_noise", "fit_range_noise",
           "fit_likelihood_field", "motion_nll"]

#: Variance floors (m², rad²) of the motion fit: keeps a variance positive where a step does not move (10 µm / 10 µrad).
_VAR_FLOOR = (1e-10, 1e-10, 1e-10)


@dataclass
class FitResult:
    """Fitted values with standard errors (NaN where none is computed) and the sample size."""

    values: dict[str, float]
    std: dict[str, float] = field(default_factory=dict)
    n: int = 0

    def __str__(self) -> str:
        parts = []
        for k, v in self.values.items():
            s = self.std.get(k, float("nan"))
            parts.append(f"{k} {v:.4g}" + ("" if not math.isfinite(s) else f" ± {s:.2g}"))
        return ", ".join(parts) + f" (n = {self.n})"


def update_steps(odom: np.ndarray, min_d_m: float, min_a_rad: float) -> np.ndarray:
    """Indices (M,) of the odometry poses (N, 3) where a filter with these update thresholds would update
    (the first pose, then each pose that moved ``min_d_m`` or turned ``min_a_rad`` since the last one)."""
    odom = np.asarray(odom, dtype=np.float64)
    keep = [0]
    for i in range(1, odom.shape[0]):
        r1, t, r2 = odometry_delta(odom[keep[-1]], odom[i])
        if t >= min_d_m or abs(angle_diff(odom[i, 2], odom[keep[-1], 2])) >= min_a_rad:
            keep.append(i)
    return np.asarray(keep, dtype=np.int64)


def _increments(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.array([odometry_delta(p, q) for p, q in zip(a, b)]).reshape(-1, 3)


def _terms(odo: np.ndarray, params: MotionParams) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The squared-step terms R1, T, R2 (K,) of :func:`motion_noise_std` for odometry increments (K, 3)."""
    r1 = np.minimum(np.abs(odo[:, 0]), np.abs(angle_diff(odo[:, 0], math.pi)))
    r2 = np.minimum(np.abs(odo[:, 2]), np.abs(angle_diff(odo[:, 2], math.pi)))
    t = np.abs(odo[:, 1])
    return (r1 * np.minimum(r1, params.noise_step_rad), t * np.minimum(t, params.noise_step_m),
            r2 * np.minimum(r2, params.noise_step_rad))


#: Below this translation (m) the direction of a step (rot1) is noise: such steps enter the fit with their
#: total rotation (rot1 + rot2) and their translation only (twice the MCL's 1 cm rot1 threshold).
SHORT_STEP_M = 0.02


def motion_nll(alphas, steps: np.ndarray, res: np.ndarray, params: MotionParams, short=None) -> float:
    """Negative log-likelihood of residuals ``res`` (K, 3) = ground truth − odometry increments (rot1, trans,
    rot2) for true steps ``steps`` (K, 3) under the motion model with ``alphas`` (4,). Rows where ``short``
    (K,) bool is true count their total rotation (variance of rot1 + rot2) and translation only."""
    a1, a2, a3, a4 = (float(v) for v in alphas)
    R1, T, R2 = _terms(steps, params)
    var = np.stack([a1 * R1 + a2 * T, a3 * T + a4 * (R1 + R2), a1 * R2 + a2 * T], axis=1) + np.array(_VAR_FLOOR)
    if short is None or not np.any(short):
        return float(0.5 * np.sum(res**2 / var + np.log(var)))
    long = ~short
    out = 0.5 * np.sum(res[long] ** 2 / var[long] + np.log(var[long]))
    rot = angle_diff(res[short, 0] + res[short, 2], 0.0)
    vr = var[short, 0] + var[short, 2]
    out += 0.5 * np.sum(rot**2 / vr + np.log(vr) + res[short, 1] ** 2 / var[short, 1] + np.log(var[short, 1]))
    return float(out)


def motion_residuals(gt, odom, params: MotionParams, steps: np.ndarray | None = None):
    """Odometry increments (K, 3) and residuals (K, 3) = ground truth − odometry in (rot1, trans, rot2)
    between the filter's update steps of one sequence (see :func:`fit_motion_noise`)."""
    gt, odom = np.asarray(gt, np.float64), np.asarray(odom, np.float64)
    if gt.shape != odom.shape or gt.ndim != 2 or gt.shape[1] != 3 or gt.shape[0] < 2:
        raise InputError(f"fit_motion_noise: need matching (N, 3) ground truth and odometry, N >= 2; got "
                         f"{gt.shape} and {odom.shape}")
    idx = update_steps(odom, params.update_min_d_m, params.update_min_a_rad) if steps is None else np.asarray(steps)
    odo = _increments(odom[idx[:-1]], odom[idx[1:]])
    tru = _increments(gt[idx[:-1]], gt[idx[1:]])
    res = np.column_stack([angle_diff(tru[:, 0], odo[:, 0]), tru[:, 1] - odo[:, 1], angle_diff(tru[:, 2], odo[:, 2])])
    return odo, res


def fit_motion_noise(gt, odom, params: MotionParams | None = None, steps: np.ndarray | None = None) -> FitResult:
    """alpha1..alpha4 by maximum likelihood of the ground-truth motion given odometry.

    Args:
        gt, odom: (N, 3) ground-truth and cumulative odometry poses of the same frames, or lists of such
            arrays (one pair per sequence; increments never cross from one sequence to the next).
        params: the motion model's other settings (noise steps, update thresholds).
        steps: indices of the frames where the filter updates (default: :func:`update_steps` with the
            update thresholds of ``params``; one array per sequence for lists); the fit uses the increments
            between consecutive ones.
    """
    from scipy.optimize import minimize

    params = params or MotionParams()
    pairs = list(zip(gt, odom)) if isinstance(gt, (list, tuple)) else [(gt, odom)]
    steps_list = steps if isinstance(steps, (list, tuple)) else [steps] * len(pairs)
    parts = [motion_residuals(g, o, params, st) for (g, o), st in zip(pairs, steps_list)]
    odo = np.concatenate([p[0] for p in parts])
    res = np.concatenate([p[1] for p in parts])
    if odo.shape[0] < 2:
        raise InputError("fit_motion_noise: the odometry hardly moves (fewer than 2 filter steps)")
    tru = np.column_stack([odo[:, 0] + res[:, 0], odo[:, 1] + res[:, 1], odo[:, 2] + res[:, 2]])
    short = (np.abs(odo[:, 1]) < SHORT_STEP_M) | (np.abs(tru[:, 1]) < SHORT_STEP_M)

    def f(theta):
        return motion_nll(np.exp(theta), tru, res, params, short)

    x0 = np.log([max(v, 1e-4) for v in (params.alpha1, params.alpha2, params.alpha3, params.alpha4)])
    opt = minimize(f, x0, method="L-BFGS-B", bounds=[(-16.0, 3.0)] * 4)
    alphas = np.exp(opt.x)
    h = _hessian(f, opt.x)
    try:
        cov = np.linalg.inv(h)
        std = alphas * np.sqrt(np.clip(np.diag(cov), 0.0, None))  # delta method: d alpha = alpha d theta
    except np.linalg.LinAlgError:
        std = np.full(4, np.nan)
    names = ("alpha1", "alpha2", "alpha3", "alpha4")
    return FitResult(dict(zip(names, map(float, alphas))), dict(zip(names, map(float, std))), int(res.shape[0]))


def _hessian(f, x: np.ndarray, h: float = 1e-3) -> np.ndarray:
    n = x.shape[0]
    out = np.empty((n, n))
    for i in range(n):
        for j in range(i, n):
            e_i, e_j = np.eye(n)[i] * h, np.eye(n)[j] * h
            v = (f(x + e_i + e_j) - f(x + e_i - e_j) - f(x - e_i + e_j) + f(x - e_i - e_j)) / (4 * h * h)
            out[i, j] = out[j, i] = v
    return out


def _sample(n: int, max_scans: int, rng: np.random.Generator) -> np.ndarray:
    return np.sort(rng.choice(n, size=min(n, max_scans), replace=False))


def _em_gauss_uniform(e: np.ndarray, width: float, iters: int = 50) -> tuple[float, float]:
    """EM for residuals e (M,) ~ w N(0, σ²) + (1 − w) U(width): returns (σ, w)."""
    sigma = max(float(np.median(np.abs(e))) * 1.4826, 1e-4)
    w = 0.8
    for _ in range(iters):
        g = w * np.exp(-0.5 * (e / sigma) ** 2) / (sigma * math.sqrt(2 * math.pi))
        r = g / (g + (1 - w) / width)
        w = float(np.clip(r.mean(), 1e-3, 1 - 1e-3))
        sigma = max(math.sqrt(float(np.sum(r * e**2) / max(r.sum(), 1e-9))), 1e-4)
    return sigma, w


def _residuals(grid, poses, ranges, lidar: LidarSpec):
    """Measured minus ray-cast ranges (N, B) at robot poses (N, 3) (NaN where either has no return)."""
    sensor = compose(np.asarray(poses, np.float64).reshape(-1, 3), np.asarray(lidar.mount_pose))
    expected = grid.raycast_poses(sensor, lidar.angles, lidar.range_max_m)
    r = np.asarray(ranges, np.float64)
    ok = valid_returns(r, lidar.range_min_m, lidar.range_max_m) & (expected < lidar.range_max_m - 1e-6)
    return np.where(ok, r - expected, np.nan), expected


def fit_range_noise(grid, poses, ranges, lidar: LidarSpec, max_scans: int = 1500, seed: int = 0,
                    bin_m: float = 1.0) -> FitResult:
    """σ(r) = sigma0_m + sigma1·r of the range noise, from residuals against the map at ground-truth poses.

    Per bin of ``bin_m`` metres of expected range, EM fits a Gaussian hit term mixed with uniform outliers
    (over ±1 m) to the residuals; a line weighted by the bins' hit counts goes through the bins' σ.
    Also returns the overall hit share.
    """
    rng = np.random.default_rng(seed)
    sel = _sample(np.asarray(poses).shape[0], max_scans, rng)
    res, exp = _residuals(grid, np.asarray(poses)[sel], np.asarray(ranges)[sel], lidar)
    ok = np.isfinite(res) & (np.abs(res) < 1.0)
    e, rr = res[ok], exp[ok]
    if e.shape[0] < 100:
        raise InputError(f"fit_range_noise: only {e.shape[0]} beams match the map; is the map of this sequence?")
    xs, ys, ws = [], [], []
    for lo in np.arange(0.0, lidar.range_max_m, bin_m):
        m = (rr >= lo) & (rr < lo + bin_m)
        if m.sum() < 200:
            continue
        s, w = _em_gauss_uniform(e[m], 2.0)
        xs.append(lo + bin_m / 2)
        ys.append(s)
        ws.append(w * m.sum())
    if len(xs) < 2:
        s, _ = _em_gauss_uniform(e, 2.0)
        return FitResult({"sigma0_m": s, "sigma1": 0.0}, n=int(e.shape[0]))
    A = np.column_stack([np.ones(len(xs)), xs]) * np.sqrt(ws)[:, None]
    coef, *_ = np.linalg.lstsq(A, np.asarray(ys) * np.sqrt(ws), rcond=None)
    _, w_all = _em_gauss_uniform(e, 2.0)
    return FitResult({"sigma0_m": float(coef[0]), "sigma1": float(coef[1]), "hit_share": w_all}, n=int(e.shape[0]))


def fit_likelihood_field(grid, poses, ranges, lidar: LidarSpec, max_distance_m: float = 2.0, max_scans: int = 1500,
                         seed: int = 0, random_term: str = "distance") -> FitResult:
    """z_hit, z_rand, sigma_hit_m and correlation_length_m of the likelihood field, at ground-truth poses.

    The endpoint distances d to the nearest obstacle (capped at ``max_distance_m``, spread uniformly over
    their map cell) are fitted by EM as
    w · HalfNormal(σ) + (1 − w) · Uniform(0, max_distance_m); the likelihood field's
    log(z_hit N(d; 0, σ) + z_rand / span) equals that mixture's log-density up to a constant when
    z_rand / z_hit = (1 − w) · span / (2 w · max_distance_m): z_hit = w with ``random_term`` 'distance'
    (span = 2 max_distance_m), smaller with 'range' (span = range_max). The correlation length is the
    endpoint gap below which the range residuals of neighbouring beams have a correlation above 1/e.
    """
    rng = np.random.default_rng(seed)
    poses = np.asarray(poses, np.float64)
    sel = _sample(poses.shape[0], max_scans, rng)
    r = np.asarray(ranges, np.float64)[sel]
    sensor = compose(poses[sel], np.asarray(lidar.mount_pose))
    ok = valid_returns(r, lidar.range_min_m, lidar.range_max_m)
    ang = sensor[:, 2:3] + lidar.angles[None, :]
    ex = sensor[:, 0:1] + r * np.cos(ang)
    ey = sensor[:, 1:2] + r * np.sin(ang)
    d = grid.distance_at(np.column_stack([ex[ok], ey[ok]]), off_map=max_distance_m)
    # the distance field is known per cell: an endpoint anywhere in an occupied cell reads 0. Spread each
    # distance over its cell (seeded) so that EM does not collapse the hit term onto the exact zeros.
    d = np.minimum(d + rng.uniform(0.0, grid.resolution, d.shape[0]), max_distance_m)
    if d.shape[0] < 100:
        raise InputError("fit_likelihood_field: too few valid beams")
    sigma, w = _em_gauss_uniform(np.concatenate([d, -d]), 2.0 * max_distance_m)  # half-normal as a folded normal
    span = 2.0 * max_distance_m if random_term == "distance" else lidar.range_max_m
    ratio = (1 - w) * span / (2 * w * max_distance_m)
    z_hit = 1.0 / (1.0 + ratio)
    ell = _correlation_length(grid, poses[sel], r, lidar, ex, ey, ok)
    return FitResult({"z_hit": z_hit, "z_rand": 1.0 - z_hit, "sigma_hit_m": sigma, "correlation_length_m": ell,
                      "hit_share": w}, n=int(d.shape[0]))


def _correlation_length(grid, poses, ranges, lidar, ex, ey, ok) -> float:
    """The endpoint gap (m) below which neighbouring beams' range residuals correlate above 1/e."""
    res, _ = _residuals(grid, poses, ranges, lidar)
    pair = ok[:, 1:] & ok[:, :-1] & np.isfinite(res[:, 1:]) & np.isfinite(res[:, :-1])
    a, b = res[:, :-1][pair], res[:, 1:][pair]
    with np.errstate(invalid="ignore"):  # endpoints of no-return beams are NaN; those pairs are not used
        gap = np.hypot(np.diff(ex, axis=1), np.diff(ey, axis=1))[pair]
    keep = (np.abs(a) < 0.5) & (np.abs(b) < 0.5)
    a, b, gap = a[keep], b[keep], gap[keep]
    edges = np.array([0.0, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0])
    last = 0.0
    for lo, hi in zip(edges[:-1], edges[1:]):
        m = (gap >= lo) & (gap < hi)
        if m.sum() < 100:
            continue
        rho = float(np.corrcoef(a[m], b[m])[0, 1])
        if rho < 1.0 / math.e:
            return float(lo if last == 0.0 else (lo + last) / 2)
        last = hi
    return float(last)
