"""HybridLocalizer: the uncertainty-gated network and Monte Carlo localization joined (DESIGN.md 4.3).

One ``step(img, scan, odom)`` per sensor frame:

1. **Network** (optional per step): pose*, u_p, u_q from one image + one scan (MC dropout,
   encoders once); the percentile gate decides whether to trust it.
2. **Initialization**: the first accepted network pose spreads the particles as a Gaussian with
   the network's uncertainty (inflated by ``init_inflation``, floored), clipped to free space.
3. **Motion update** from the odometry increment.
4. **Injection (mixture proposal)**: a fraction φ of the particles is drawn from the network's
   distribution q instead of the motion model. All particles then carry the importance correction
   of the deterministic mixture ``log π(x) - log((1 - φ) π(x) + φ q(x))``, where π is the predicted
   prior (a Gaussian kernel density of the predicted particles plus a small kidnap floor ε_k times a
   uniform density over free space: the robot may have been moved). This divides out the proposal
   density, unlike als_ros.
5. **Scan update** (likelihood field) and the **network measurement**: each accepted network pose
   multiplies the weights by a heavy-tailed likelihood ``(1 - ε) N(x; pose*, Σ) + ε U(x)``.
6. Normalize, maybe resample, estimate.
7. **Lost detection and recovery**: the estimate is suspect when its scan fit (mean per-beam
   log-likelihood) falls below ``lost_fit`` or when ``disagree_count`` consecutive accepted network
   poses lie beyond Mahalanobis ``disagree_mahalanobis`` of the estimate. The localizer switches to
   the network hypothesis only if the best of a few poses drawn around it explains the scan better
   than the estimate by ``switch_margin`` (per beam) — a confidently wrong network output in a
   symmetric corridor does not throw away a correct track.

Status is ``uninitialized`` until the first accepted network pose (or a call of
:meth:`HybridLocalizer.initialize`), ``recovering`` for a while after each (re-)initialization,
``lost`` while the estimate is suspect and no network hypothesis passed the check, and
``tracking`` otherwise. Every (re-)initialization is given as ``Estimate.reason``.

Heading variance from u_q: the network outputs q = (cos θ, sin θ); a small heading error δθ moves
q by |δθ| along the unit circle, so the heading variance is taken as
:attr:`Prediction.heading_var_rad2` (see :mod:`hybridloc.net.predictor`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc.config import load_params, read_yaml
from hybridloc.errors import ConfigError, InputError
from hybridloc.geometry import angle_diff, compose, relative, wrap_angle
from hybridloc.grid import OccupancyGrid, load_map
from hybridloc.mcl import Estimate, MCLParams, MonteCarloLocalizer
from hybridloc.sensors import LidarSpec, Scan

__all__ = ["HybridParams", "HybridLocalizer", "HybridEstimate", "prediction_covariance", "load_localization_config",
           "read_localization_config"]

STATUSES = ("uninitialized", "tracking", "lost", "recovering")


@dataclass
class HybridParams:
    """Parameters of the hybrid localizer (DESIGN.md 4.3).

    Attributes:
        use_gate: False = every network output is accepted (the ``hybrid-nogate`` ablation).
        gate_percentile: which validation-fit threshold of RUN/gate.json to use (100/90/80/70).
        network_every: run the network every k-th step (1 = every frame).
        init_particles: particles spread at (re-)initialization.
        init_inflation: the network's standard deviations are multiplied by this when spreading.
        init_pos_std_floor_m / init_yaw_std_floor_rad: lower bounds of that spread.
        net_update: use accepted network poses as an extra measurement update.
        net_outlier_eps: ε of the heavy-tailed network likelihood (1 - ε) N + ε U.
        net_cov_inflation: the network covariance is inflated by this (variance factor) in the update.
        inject_fraction: φ, share of particles drawn from the network distribution per accepted pose.
        inject_rejected_fraction: the same for outputs the gate rejected (a proposal only: its density is
            divided out, so it adds no evidence; 0 = rejected outputs are ignored entirely).
        inject_when_agreeing: also inject while tracking when the network pose lies within
            ``disagree_mahalanobis`` of the estimate and within ``inject_agree_dist_m`` of it (off: those
            particles would land in the cloud anyway).
        inject_agree_dist_m: a network pose farther than this (m) from the estimate is injected even when
            its Mahalanobis distance agrees: a broad network distribution (u_p of several m²) "agrees" with
            a look-alike place metres away, and without injected particles near the network pose the filter
            could never leave that place (office kidnaps: estimates parked 4.8 m off, fit 0.3 vs 0.62
            per beam at the truth).
        kidnap_prior: ε_k, prior probability per step that the robot was moved (uniform floor of π).
        kde_bandwidth_m / kde_bandwidth_rad: kernel size of the predicted-prior density π.
        lost_fit: estimate suspect when its mean per-beam log-likelihood is below this.
        disagree_mahalanobis: an accepted network pose farther than this (Mahalanobis, 3 dof) disagrees.
        disagree_count: that many consecutive disagreeing accepted poses make the estimate suspect.
        switch_margin: a network hypothesis must beat the estimate's fit by this (per beam) to switch.
        switch_candidates: poses drawn around the network pose for the scan check.
        switch_refine_rounds: coarse-to-fine rounds that refine the best candidates before the check.
        switch_confirmations: consecutive frames on which the hypothesis (carried by odometry, refined
            locally) must beat the estimate before the switch (more guards against one-frame look-alikes).
        switch_pos_std_m / switch_yaw_std_rad: spread of the particles around a verified hypothesis.
        recovering_steps: status stays 'recovering' this many steps after a (re-)initialization,
            unless the particle spread is already below ``converged_std_m``.
        converged_std_m: position std under which the filter counts as converged.
        move_steps: for this many steps after each (re-)initialization, and after each step in which the
            estimate jumped by more than ``move_jump_m`` from where odometry carried the previous one
            (a recovery through injected particles), the filter also runs
            :meth:`MonteCarloLocalizer.move` (resample-move on the scan), so the cloud climbs to the
            scan's optimum instead of diffusing there by motion noise (0 = off). Kept short (8 steps, 1 s
            at 8 Hz): the move target is the scan likelihood alone, and over longer stretches it pulls a
            converged cloud toward look-alike optima (restaurant kidnap trials 4 and 10: first-segment
            error 0.150 / 0.159 m with 40 steps, 0.083 / 0.077 m with 8, 0.082 / 0.078 m for MCL).
        move_jump_m: the jump that restarts those steps (m).
        move_iterations: Metropolis–Hastings steps per particle in each of those steps.
        move_pos_std_m / move_yaw_std_rad: their random-walk step sizes.
    """

    use_gate: bool = True
    gate_percentile: float = 70.0
    network_every: int = 1
    init_particles: int = 2000
    init_inflation: float = 2.0
    init_pos_std_floor_m: float = 0.25
    init_yaw_std_floor_rad: float = 0.15
    net_update: bool = True
    net_outlier_eps: float = 0.3
    net_cov_inflation: float = 4.0
    inject_fraction: float = 0.05
    inject_rejected_fraction: float = 0.05
    inject_when_agreeing: bool = False
    inject_agree_dist_m: float = 1.0
    kidnap_prior: float = 0.01
    kde_bandwidth_m: float = 0.3
    kde_bandwidth_rad: float = 0.2
    lost_fit: float = -2.0
    disagree_mahalanobis: float = 4.0
    disagree_count: int = 3
    switch_margin: float = 0.3
    switch_candidates: int = 1000
    switch_refine_rounds: int = 2
    switch_confirmations: int = 1
    switch_pos_std_m: float = 0.15
    switch_yaw_std_rad: float = 0.08
    recovering_steps: int = 16
    converged_std_m: float = 0.3
    move_steps: int = 8
    move_jump_m: float = 0.5
    move_iterations: int = 2
    move_pos_std_m: float = 0.05
    move_yaw_std_rad: float = 0.02

    def __post_init__(self):
        def need(cond, name, msg):
            if not cond:
                raise ConfigError(f"hybrid.{name}: {msg}")

        need(self.network_every >= 1, "network_every", "must be >= 1")
        need(self.init_particles >= 1, "init_particles", "must be >= 1")
        need(self.init_inflation > 0, "init_inflation", "must be > 0")
        need(0 <= self.net_outlier_eps < 1, "net_outlier_eps", "must be in [0, 1)")
        need(0 <= self.inject_fraction < 1, "inject_fraction", "must be in [0, 1)")
        need(0 <= self.inject_rejected_fraction < 1, "inject_rejected_fraction", "must be in [0, 1)")
        need(self.inject_agree_dist_m >= 0, "inject_agree_dist_m", "must be >= 0")
        need(0 < self.kidnap_prior < 1, "kidnap_prior", "must be in (0, 1)")
        need(self.kde_bandwidth_m > 0 and self.kde_bandwidth_rad > 0, "kde_bandwidth_*", "must be > 0")
        need(self.disagree_count >= 1, "disagree_count", "must be >= 1")
        need(self.switch_candidates >= 1, "switch_candidates", "must be >= 1")
        need(self.switch_refine_rounds >= 0, "switch_refine_rounds", "must be >= 0")
        need(self.switch_confirmations >= 1, "switch_confirmations", "must be >= 1")
        need(self.move_steps >= 0 and self.move_iterations >= 0, "move_steps / move_iterations", "must be >= 0")
        need(self.move_pos_std_m > 0 and self.move_yaw_std_rad > 0, "move_*_std", "must be > 0")


@dataclass
class HybridEstimate(Estimate):
    """An :class:`~hybridloc.mcl.Estimate` plus what the network said this step.

    Attributes:
        network_pose: (3,) the network's pose* this step, or None if the network did not run.
        network_accepted: whether the gate accepted it.
        u_p, u_q: the network's uncertainties (m², (cos, sin)-variance), NaN if it did not run.
    """

    network_pose: np.ndarray | None = None
    network_accepted: bool = False
    u_p: float = float("nan")
    u_q: float = float("nan")


def prediction_covariance(pred, inflation: float = 1.0, pos_floor_m: float = 0.0,
                          yaw_floor_rad: float = 0.0) -> np.ndarray:
    """3×3 covariance (m², m², rad²) of a network prediction.

    u_p is the total position variance (sum over x and y, m²), so each axis gets u_p / 2; the
    heading variance is the prediction's ``heading_var_rad2``. ``inflation`` multiplies the standard
    deviations; the floors bound them from below.
    """
    sp = max(math.sqrt(max(float(pred.u_p), 0.0) / 2.0) * inflation, pos_floor_m, 1e-3)
    st = max(math.sqrt(max(float(pred.heading_var_rad2), 0.0)) * inflation, yaw_floor_rad, 1e-3)
    st = min(st, math.pi)
    return np.diag([sp**2, sp**2, st**2])


def _gauss_logpdf(poses: np.ndarray, mean: np.ndarray, cov: np.ndarray) -> np.ndarray:
    """log N(poses; mean, cov) for (N, 3) poses, with the heading difference wrapped."""
    d = poses - mean
    d[:, 2] = angle_diff(poses[:, 2], mean[2])
    inv = np.linalg.inv(cov)
    m = np.einsum("ni,ij,nj->n", d, inv, d)
    _, logdet = np.linalg.slogdet(cov)
    return -0.5 * (m + logdet + 3.0 * math.log(2.0 * math.pi))


class HybridLocalizer:
    """Network + MCL localizer. Build it with :meth:`from_config` or directly.

    Args:
        grid: the map.
        predictor: a :class:`hybridloc.net.Predictor` (or anything with ``predict(img, ranges)``
            returning a Prediction), or None for MCL alone.
        gate: object with ``accept(prediction) -> bool`` (ignored when ``params.use_gate`` is False).
        lidar: the LiDAR description (beam count, range limits, mounting pose).
        mcl_params, params: model parameters.
        rng: the one generator of this localizer (seeded by the caller).
    """

    def __init__(self, grid: OccupancyGrid, predictor=None, gate=None, lidar: LidarSpec | None = None,
                 mcl_params: MCLParams | None = None, params: HybridParams | None = None,
                 rng: np.random.Generator | None = None):
        if rng is None:
            raise ConfigError("HybridLocalizer needs rng=np.random.default_rng(seed): every draw is seeded")
        self.grid = grid
        self.predictor = predictor
        self.gate = gate
        self.lidar = lidar or getattr(predictor, "lidar", None) or LidarSpec()
        self.params = params or HybridParams()
        self.mcl_params = mcl_params or MCLParams()
        self.rng = rng
        self.mcl = MonteCarloLocalizer(grid, self.mcl_params, rng, lidar=self.lidar)
        self._odom: np.ndarray | None = None  # last valid odometry
        self.status = "uninitialized"
        self.reason: str | None = None
        self.n_steps = 0
        self._since_init = 0
        self._disagree = 0
        self._pending = None  # (pose, odom, frames confirmed, why) of a network hypothesis under test
        self._last_est: Estimate | None = None
        self._last_est_odom: np.ndarray | None = None  # the odometry at _last_est
        self._moves_left = 0
        self._free_area_m2 = float(grid.free_mask.sum()) * grid.resolution**2
        self._log_uniform = -math.log(max(self._free_area_m2, 1e-9) * 2.0 * math.pi)
        self.events: list[dict] = []

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_config(cls, map_path, run_dir=None, config=None, seed: int = 0, mc_samples: int | None = None,
                    **overrides) -> HybridLocalizer:
        """Build from a map YAML, a trained run folder (or None: MCL only) and a config YAML.

        The config has two optional sections, ``mcl:`` (:class:`MCLParams`) and ``hybrid:``
        (:class:`HybridParams`); ``overrides`` replace fields of ``hybrid``. Without a config,
        configs/hybrid/default.yaml is used (the same default as ``hybridloc replay`` and ``kidnap``).
        """
        grid = map_path if isinstance(map_path, OccupancyGrid) else load_map(map_path)
        mcl_params, params = load_localization_config(config, **overrides)
        predictor = gate = None
        lidar = None
        if run_dir is not None:
            from hybridloc.net import Gate, Predictor

            kw = {} if mc_samples is None else {"mc_samples": mc_samples}
            predictor = Predictor.load(run_dir, seed=seed, **kw)
            gate = Gate.load(run_dir, percentile=params.gate_percentile)
            lidar = predictor.lidar
        return cls(grid, predictor, gate, lidar, mcl_params, params, np.random.default_rng(seed))

    # ------------------------------------------------------------------ public API
    def initialize(self, pose, cov, reason: str = "init: given pose") -> None:
        """(Re-)initialize the particles as a Gaussian (mean (3,), cov (3, 3)), clipped to free space."""
        pose = np.asarray(pose, dtype=np.float64)
        cov = np.asarray(cov, dtype=np.float64)
        if pose.shape != (3,) or not np.all(np.isfinite(pose)):
            raise InputError(f"initialize: pose must be 3 finite numbers, got {pose}")
        if cov.shape != (3, 3) or not np.all(np.isfinite(cov)):
            raise InputError(f"initialize: cov must be a finite 3x3 matrix, got shape {cov.shape}")
        self.mcl.init_gaussian(pose, cov, n=self.params.init_particles)
        self.status = "recovering"
        self.reason = reason
        self._since_init = 0
        self._moves_left = self.params.move_steps
        self._disagree = 0
        self._pending = None
        self.events.append({"step": self.n_steps, "reason": reason, "pose": pose.tolist()})

    def step(self, img, scan, odom, stamp: float | None = None) -> HybridEstimate:
        """Process one frame.

        Args:
            img: (H, W, 3) uint8 RGB image, or None (no camera this frame: the network runs
                scan-only if its mode allows, else it is skipped; flag ``no_image``).
            scan: a :class:`Scan` or (B,) ranges for this localizer's LiDAR, or None (predict only;
                flag ``no_scan``). NaN/inf/out-of-range beams are "no return".
            odom: (3,) cumulative odometry pose. Non-finite odometry is not applied (flag ``bad_odom``);
                jumps are flagged by the motion model (``odom_jump``).
            stamp: time (s), carried into the Estimate.

        Returns:
            HybridEstimate with pose, covariance, status, reason and per-stage ``timings_ms``.
        """
        p = self.params
        timings: dict[str, float] = {}
        flags: list[str] = []
        scan = self._as_scan(scan, flags)
        odom = self._as_odom(odom, flags)

        t0 = time.perf_counter()
        pred = None
        if self.predictor is not None and self.n_steps % p.network_every == 0:
            pred = self._predict(img, scan, flags)
            if pred is not None and not (np.all(np.isfinite(pred.pose)) and math.isfinite(pred.u_p)
                                         and math.isfinite(pred.u_q) and math.isfinite(pred.heading_var_rad2)):
                flags.append("bad_network_output")  # a non-finite pose or uncertainty: dropped this step
                pred = None
        accepted = False
        if pred is not None:
            accepted = True if (not p.use_gate or self.gate is None) else bool(self.gate.accept(pred))
        timings["network_ms"] = (time.perf_counter() - t0) * 1e3
        self.n_steps += 1

        if self.status == "uninitialized":
            if not accepted:
                if odom is not None:
                    self.mcl.predict(odom)  # keeps the odometry reference current
                return self._uninitialized_estimate(pred, accepted, flags, timings, stamp)
            self.initialize(pred.pose, prediction_covariance(pred, p.init_inflation, p.init_pos_std_floor_m,
                                                             p.init_yaw_std_floor_rad),
                            reason=f"init: first accepted network pose (u_p={pred.u_p:.3g} m2)")

        net_cov = None
        proposal = measurement = None
        if pred is not None:
            net_cov = prediction_covariance(pred, 1.0, 0.05, 0.02) * p.net_cov_inflation
            # any network output may serve as a proposal (its density is divided out); only outputs the gate
            # accepts count as evidence (the measurement update and the switch check)
            phi = p.inject_fraction if accepted else p.inject_rejected_fraction
            if phi > 0 and not p.inject_when_agreeing and self.status == "tracking" and self._last_est is not None \
                    and self._mahalanobis(pred.pose, net_cov, self._last_est) <= p.disagree_mahalanobis \
                    and math.dist(pred.pose[:2], self._last_est.pose[:2]) <= p.inject_agree_dist_m:
                phi = 0.0  # the hypothesis lies inside the tracked cloud: particles are already there
            if phi > 0:
                def proposal(mean=pred.pose, cov=net_cov, phi=phi):
                    self._inject(mean, cov, phi)
            if accepted and p.net_update:
                def measurement(poses, mean=pred.pose, cov=net_cov):
                    return self._net_loglik(poses, mean, cov)
        t1 = time.perf_counter()
        if scan is None:
            if odom is not None:
                self.mcl.predict(odom)
            est = self.mcl.estimate()
        else:
            o = odom if odom is not None else self._odom
            est = self.mcl.update(o, scan, proposal=proposal, measurement=measurement) if o is not None \
                else self.mcl.estimate()
            if self._jumped(est, odom):
                self._moves_left = p.move_steps
            if self._moves_left > 0 and p.move_iterations > 0:
                self._moves_left -= 1
                t2 = time.perf_counter()
                if self.mcl.move(p.move_iterations, p.move_pos_std_m, p.move_yaw_std_rad):
                    est = self.mcl.estimate()
                timings["move_ms"] = (time.perf_counter() - t2) * 1e3
        timings["filter_ms"] = (time.perf_counter() - t1) * 1e3

        t1 = time.perf_counter()
        est = self._lost_and_recovery(est, pred, accepted, net_cov, scan, flags)
        self._last_est = est
        self._last_est_odom = None if odom is None else np.asarray(odom, dtype=np.float64).copy()
        timings["lost_check_ms"] = (time.perf_counter() - t1) * 1e3
        timings["total_ms"] = timings["network_ms"] + timings["filter_ms"] + timings["lost_check_ms"]
        timings.update({f"filter.{k}": v for k, v in (est.timings_ms or {}).items()})
        return HybridEstimate(
            **{**est.__dict__, "status": self.status, "reason": self.reason,
               "flags": tuple(sorted(set(est.flags) | set(flags))), "timings_ms": timings, "stamp": stamp},
            network_pose=None if pred is None else np.asarray(pred.pose, dtype=np.float64),
            network_accepted=accepted,
            u_p=float("nan") if pred is None else float(pred.u_p),
            u_q=float("nan") if pred is None else float(pred.u_q),
        )

    # ------------------------------------------------------------------ inputs
    def _as_scan(self, scan, flags) -> Scan | None:
        if scan is None:
            flags.append("no_scan")
            return None
        if isinstance(scan, Scan):
            if scan.num_beams != self.lidar.num_beams:
                raise InputError(f"scan: expected {self.lidar.num_beams} beams for this sensor, got {scan.num_beams}")
            s = scan
        else:
            s = Scan.from_spec(np.asarray(scan, dtype=np.float32), self.lidar)
        if not s.valid.any():
            flags.append("no_valid_beams")
        return s

    def _as_odom(self, odom, flags) -> np.ndarray | None:
        if odom is None:
            flags.append("no_odom")
            return None
        try:
            o = np.asarray(odom, dtype=np.float64)
        except (TypeError, ValueError):
            raise InputError(f"odom: expected 3 numbers (x, y, theta), got {odom!r:.80}") from None
        if o.shape != (3,):
            raise InputError(f"odom: expected a (3,) pose (x, y, theta), got shape {o.shape}")
        if not np.all(np.isfinite(o)):
            flags.append("bad_odom")
            return None
        self._odom = o
        return o

    def _predict(self, img, scan: Scan | None, flags):
        if scan is None:
            return None
        mode = getattr(self.predictor, "mode", "fusion")
        if img is None and mode != "scan":
            flags.append("no_image")
            return None
        ranges = np.where(scan.valid, scan.ranges, np.nan).astype(np.float32)
        return self.predictor.predict(None if mode == "scan" else img, ranges)

    # ------------------------------------------------------------------ network terms
    def _net_loglik(self, poses: np.ndarray, mean: np.ndarray, cov: np.ndarray) -> np.ndarray:
        """Heavy-tailed log-likelihood log((1 - ε) N(x; mean, cov) + ε U(x)) of poses (N, 3)."""
        eps = self.params.net_outlier_eps
        lg = _gauss_logpdf(poses, np.asarray(mean, dtype=np.float64), cov)
        if eps <= 0:
            return lg
        return np.logaddexp(math.log1p(-eps) + lg, math.log(eps) + self._log_uniform)

    def _log_prior(self, x: np.ndarray, ref: np.ndarray, ref_logw: np.ndarray) -> np.ndarray:
        """log π(x): Gaussian KDE of the predicted particles (weighted) with a kidnap floor."""
        from hybridloc._kde import log_kde_se2

        p = self.params
        h = np.array([p.kde_bandwidth_m, p.kde_bandwidth_m, p.kde_bandwidth_rad])
        w = ref_logw - np.logaddexp.reduce(ref_logw)
        kde = log_kde_se2(np.ascontiguousarray(x), np.ascontiguousarray(ref), np.ascontiguousarray(w), h)
        return np.logaddexp(math.log1p(-p.kidnap_prior) + kde, math.log(p.kidnap_prior) + self._log_uniform)

    def _inject(self, mean: np.ndarray, cov: np.ndarray, phi: float) -> None:
        """Mixture proposal: replace φ N particles with draws from N(mean, cov) and correct all weights."""
        n = self.mcl.n
        m = max(1, int(round(phi * n)))
        poses = self.mcl.poses
        logw = self.mcl.log_weights
        # the predicted prior π from a subsample of the predicted particles
        k = min(n, 64)
        idx = self.rng.choice(n, size=k, replace=False) if n > k else np.arange(n)
        ref, ref_w = poses[idx].copy(), logw[idx].copy()
        new = self.rng.multivariate_normal(mean, cov, size=m)
        new[:, 2] = wrap_angle(new[:, 2])
        replace_idx = self.rng.choice(n, size=m, replace=False)
        all_poses = poses.copy()
        all_poses[replace_idx] = new
        inside = self.grid.is_free(all_poses[:, :2])
        # the correction matters only where q is not negligible next to π; elsewhere it is the constant
        # log(1 / (1 - φ)) up to the kidnap floor, so evaluate the KDE only near the network pose
        lq = _gauss_logpdf(all_poses, mean, cov)
        near = lq > lq.max() - 12.0  # beyond, φ q < 1e-2 of the kidnap floor of π
        near[replace_idx] = True
        corr = np.full(n, -math.log1p(-phi))
        lpi = self._log_prior(all_poses[near], ref, ref_w)
        mix = np.logaddexp(math.log1p(-phi) + lpi, math.log(phi) + lq[near])
        corr[near] = lpi - mix
        new_logw = logw.copy()
        new_logw[replace_idx] = np.logaddexp.reduce(logw) - math.log(n)  # fresh particles start at the mean weight
        new_logw = new_logw + corr
        new_logw[~inside] = -np.inf  # a pose inside a wall has zero prior
        self.mcl.propose(all_poses, new_logw)

    # ------------------------------------------------------------------ lost detection
    def _fit_at(self, poses: np.ndarray, scan: Scan) -> np.ndarray:
        """Mean per-beam log-likelihood of the scan at poses (N, 3) (the Estimate.fit scale)."""
        lf = self.mcl.field_for(self.lidar.range_max_m)
        ll, k = lf.log_likelihood(poses, scan, self.lidar.mount_pose)
        bw = lf.params.beam_weight if lf.params.beam_weight > 0 else 1.0
        return ll / (bw * max(k, 1))

    def _jumped(self, est: Estimate, odom) -> bool:
        """True when the estimate lies more than ``move_jump_m`` from the previous one carried by odometry."""
        if self._last_est is None or self._last_est_odom is None or odom is None:
            return False
        carried = compose(self._last_est.pose, relative(self._last_est_odom, odom))
        return math.hypot(est.pose[0] - carried[0], est.pose[1] - carried[1]) > self.params.move_jump_m

    @staticmethod
    def _mahalanobis(pose, net_cov, est) -> float:
        """Mahalanobis distance (3 dof) between a network pose and an estimate, both covariances summed."""
        d = np.asarray(pose, dtype=np.float64) - est.pose
        d[2] = angle_diff(pose[2], est.pose[2])
        s = net_cov + est.cov + np.diag([1e-4, 1e-4, 1e-4])
        return float(math.sqrt(max(d @ np.linalg.solve(s, d), 0.0)))

    def _lost_and_recovery(self, est: Estimate, pred, accepted: bool, net_cov, scan, flags) -> Estimate:
        p = self.params
        self._since_init += 1
        suspect_fit = scan is not None and np.isfinite(est.fit) and est.fit < p.lost_fit
        if accepted:
            maha = self._mahalanobis(pred.pose, net_cov, est)
            self._disagree = self._disagree + 1 if maha > p.disagree_mahalanobis else 0
        suspect = suspect_fit or self._disagree >= p.disagree_count
        switched = self._verify_hypothesis(est, pred, accepted, net_cov, scan, suspect, suspect_fit, flags)
        if switched is not None:
            return switched
        if self.status == "recovering":
            spread = math.sqrt(max(est.cov[0, 0] + est.cov[1, 1], 0.0))
            if not suspect and (self._since_init >= p.recovering_steps or spread < p.converged_std_m):
                self.status = "tracking"
        elif suspect_fit or (suspect and not accepted):
            self.status = "lost"
        elif self.status == "lost" and not suspect:
            self.status = "tracking"
        elif self.status == "tracking" and suspect:
            self.status = "lost"
        return est

    def _verify_hypothesis(self, est, pred, accepted, net_cov, scan, suspect, suspect_fit, flags):
        """The switch check: a network hypothesis must explain the scan better than the estimate on
        ``switch_confirmations`` consecutive frames (carried along by odometry and refined locally each
        frame) before the localizer re-initializes there. Returns the new Estimate if it switched."""
        p = self.params
        if scan is None or not scan.valid.any() or self._odom is None:
            return None
        cur = float(est.fit) if np.isfinite(est.fit) else -np.inf
        if self._pending is not None:
            pose, odom, hits, why = self._pending
            moved = compose(pose, relative(odom, self._odom))
            cloud = np.vstack([moved, moved + self.rng.normal(0.0, 1.0, (63, 3)) * [0.05, 0.05, 0.03]])
            cloud[:, 2] = wrap_angle(cloud[:, 2])
            fits = self._fit_at(cloud, scan)
            b = int(np.argmax(fits))
            if fits[b] > cur + p.switch_margin:
                self._pending = (cloud[b], self._odom.copy(), hits + 1, why)
            else:
                self._pending = None
                flags.append("network_hypothesis_rejected")
        if self._pending is None and suspect and accepted:
            cand = self.rng.multivariate_normal(pred.pose, net_cov, size=p.switch_candidates)
            cand[:, 2] = wrap_angle(cand[:, 2])
            cand = cand[self.grid.is_free(cand[:, :2])]
            if len(cand):
                best, best_fit = self._best_candidate(cand, scan)
                if best_fit > cur + p.switch_margin and p.switch_refine_rounds > 0:
                    # compare like with like: the estimate refined the same way (a correct but slightly
                    # offset estimate in clutter fits worse than a refined look-alike elsewhere)
                    near = self._jitter_free(np.tile(est.pose, (max(p.switch_candidates // 4, 10), 1)),
                                             np.array([0.1, 0.1, 0.05]))
                    cur = max(cur, self._best_candidate(np.vstack([est.pose, near]), scan)[1])
                if best_fit > cur + p.switch_margin:
                    why = "scan fit" if suspect_fit else f"{self._disagree} disagreeing network poses"
                    self._pending = (best, self._odom.copy(), 1, why)
                else:
                    flags.append("network_hypothesis_rejected")
        if self._pending is not None and self._pending[2] >= p.switch_confirmations:
            pose, _, hits, why = self._pending
            self._pending = None
            fit = float(self._fit_at(pose[None], scan)[0])
            # the hypothesis already explains the scan: spread tightly around it
            self.initialize(pose, np.diag([p.switch_pos_std_m**2, p.switch_pos_std_m**2, p.switch_yaw_std_rad**2]),
                            reason=f"reinit: {why}; network hypothesis fits the scan better on {hits} frames "
                                   f"({fit:.2f} vs {cur:.2f} per beam)")
            return self.mcl.estimate()
        return None

    def _jitter_free(self, centres: np.ndarray, std: np.ndarray) -> np.ndarray:
        """centres (M, 3) plus Gaussian noise of std (3,), heading wrapped; the draws in free space."""
        x = centres + self.rng.standard_normal(centres.shape) * std
        x[:, 2] = wrap_angle(x[:, 2])
        return x[self.grid.is_free(x[:, :2])]

    def _best_candidate(self, cand: np.ndarray, scan: Scan) -> tuple[np.ndarray, float]:
        """The best-fitting of candidate poses (N, 3), refined coarse to fine: each of
        ``switch_refine_rounds`` rounds draws ``switch_candidates // 2`` poses around the 10 best so far
        with the step halved (0.2 m / 0.1 rad first). Returns (pose (3,), mean per-beam fit)."""
        p = self.params
        fits = self._fit_at(cand, scan)
        step = np.array([0.2, 0.2, 0.1])
        for _ in range(p.switch_refine_rounds):
            top = cand[np.argsort(fits)[-10:]]
            new = self._jitter_free(top[self.rng.integers(0, len(top), max(p.switch_candidates // 2, 10))], step)
            if len(new):
                cand = np.vstack([top, new])
                fits = np.concatenate([np.sort(fits)[-10:], self._fit_at(new, scan)])
            step = step / 2
        b = int(np.argmax(fits))
        return cand[b], float(fits[b])

    def _uninitialized_estimate(self, pred, accepted, flags, timings, stamp) -> HybridEstimate:
        x0, y0, x1, y1 = self.grid.bounds
        pose = np.array([(x0 + x1) / 2, (y0 + y1) / 2, 0.0]) if pred is None else np.asarray(pred.pose, float)
        cov = np.diag([((x1 - x0) / 2) ** 2, ((y1 - y0) / 2) ** 2, math.pi**2])
        timings["total_ms"] = sum(timings.values())
        return HybridEstimate(
            pose=pose, cov=cov, status="uninitialized", n_particles=0, ess=0.0, fit=0.0,
            reason="waiting for an accepted network pose" if self.predictor is not None else "no network: call "
            "initialize()", flags=tuple(sorted(set(flags))), timings_ms=timings, stamp=stamp,
            network_pose=None if pred is None else np.asarray(pred.pose, float), network_accepted=accepted,
            u_p=float("nan") if pred is None else float(pred.u_p),
            u_q=float("nan") if pred is None else float(pred.u_q),
        )


def default_config_path() -> Path | None:
    """configs/hybrid/default.yaml of the source tree, or None when it is not there."""
    c = Path(__file__).resolve().parent.parent / "configs" / "hybrid" / "default.yaml"
    return c if c.is_file() else None


def read_localization_config(config=None) -> tuple[dict, dict, str]:
    """The 'mcl:' and 'hybrid:' sections (plain dicts) of a config YAML, and its name for messages.

    ``config=None`` reads configs/hybrid/default.yaml (empty sections if it is absent). Unknown
    sections raise ConfigError naming the file.
    """
    config = config if config is not None else default_config_path()
    cfg = read_yaml(config) if config else {}
    unknown = set(cfg) - {"mcl", "hybrid"}
    if unknown:
        raise ConfigError(f"{config}: unknown section(s) {sorted(unknown)}; expected 'mcl' and 'hybrid'")
    return dict(cfg.get("mcl") or {}), dict(cfg.get("hybrid") or {}), str(config) if config else "config"


def load_localization_config(config=None, **hybrid_overrides) -> tuple[MCLParams, HybridParams]:
    """(MCLParams, HybridParams) from a config YAML (see :func:`read_localization_config`)."""
    mcl, hyb, where = read_localization_config(config)
    return (load_params(MCLParams, mcl, where=f"{where}: mcl"),
            load_params(HybridParams, hyb, where=f"{where}: hybrid", **hybrid_overrides))
