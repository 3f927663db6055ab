"""HybridLocalizer: the uncertainty-gated network and Monte Carlo localization joined (DESIGN.md 4.3).

One ``step(img, scan, odom)`` per sensor frame composes small parts:

1. **Network and gate** (optional per step): pose*, u_p, u_q from one image + one scan (MC dropout,
   encoders once); the percentile gate decides whether to trust it (:class:`NetworkOutput`).
2. **Initialization**: the first accepted network pose spreads the particles as a Gaussian with the
   network's uncertainty (``init``), clipped to free space.
3. **Filter step** of the MCL with two hooks: the **mixture proposal** (:mod:`~hybridloc.hybrid.proposal`)
   after the motion update, the heavy-tailed **network measurement** (:mod:`~hybridloc.hybrid.measurement`)
   after the scan update; then **resample-move** (``move``) for a few steps after each
   (re-)initialization and after each jump of the estimate.
4. **Lost detection and recovery**: the MCL's lost detector (:mod:`hybridloc.mcl.lost`: scan fit and
   disagreeing network poses) marks the estimate suspect; the **switch check**
   (:mod:`~hybridloc.hybrid.recovery`) re-initializes only at a network hypothesis that explains the scan
   better than the estimate; the **held track** (:mod:`~hybridloc.hybrid.held`) takes back a jump the filter made
   without it where the track it left fits the scan better by the same margin; where the scan fit is low or
   dropped, the **global scan search** (:mod:`~hybridloc.hybrid.search`) proposes the places the scan itself
   names, and watches the others until the scan and the network, summed over the frames, decide.
5. **Status** (:mod:`~hybridloc.hybrid.status`).

``update(scan, odom, network)`` is the same step with a precomputed network output (what experiments
that cache the network's outputs call). Every (re-)initialization is given as ``Estimate.reason`` and
appended to ``events``.
"""

from __future__ import annotations

import math
import time
from functools import partial

import numpy as np

from hybridloc.errors import ConfigError, InputError
from hybridloc.geometry import compose, relative
from hybridloc.grid import OccupancyGrid, load_map
from hybridloc.hybrid.held import HeldTrack
from hybridloc.hybrid.measurement import NetworkOutput, is_finite_prediction, network_loglik, prediction_covariance
from hybridloc.hybrid.params import HybridParams
from hybridloc.hybrid.proposal import MixtureProposal, injection_fraction
from hybridloc.hybrid.recovery import SwitchCheck, may_vote
from hybridloc.hybrid.report import HybridEstimate, report, uninitialized_estimate
from hybridloc.hybrid.search import PlaceSearch
from hybridloc.hybrid.status import StatusMachine, position_spread
from hybridloc.mcl import Estimate, MCLParams, MonteCarloLocalizer, mahalanobis
from hybridloc.sensors import LidarSpec, Scan, as_odometry, as_scan

__all__ = ["HybridLocalizer", "HybridEstimate"]


class HybridLocalizer:
    """Network + MCL localizer. Build it with :meth:`from_config` or directly.

    Args:
        grid: the map.
        predictor: a :class:`hybridloc.net.Predictor` (or anything with ``predict(img, ranges)`` returning a
            Prediction and a ``mode``), or None for MCL alone (or for outputs given to :meth:`update`).
        gate: object with ``accept(prediction) -> bool`` (ignored when ``params.gate.enabled`` is False).
        lidar: the LiDAR description (beam count, range limits, mounting pose).
        mcl_params, params: model parameters (:class:`~hybridloc.mcl.MCLParams`, :class:`HybridParams`).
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
        self.lost = self.mcl.lost
        area_m2 = float(grid.free_mask.sum()) * grid.resolution**2
        self.log_uniform = -math.log(max(area_m2, 1e-9) * 2.0 * math.pi)  # uniform over free space x headings
        self.proposal = MixtureProposal(self.params.injection, grid, self.log_uniform, rng)
        self.switch = SwitchCheck(self.params.switch, grid.is_free, rng, self.mcl_params.lost.disagree_mahalanobis,
                                  self.params.injection.agree_dist_m, self.mcl_params.lost.disagree_after)
        self.held = HeldTrack(self.switch, self.params.injection.agree_dist_m)
        self.search = PlaceSearch(grid, self.params.search)
        self.status_machine = StatusMachine(self.params.status)
        self.reason: str | None = None
        self.n_steps = 0
        self.events: list[dict] = []
        self._odom: np.ndarray | None = None  # the last valid odometry
        self._last_est: Estimate | None = None
        self._last_est_odom: np.ndarray | None = None  # the odometry at _last_est
        self._moves_left = 0
        self._fed_network = False  # update() was given network outputs: the network exists, outside
        self._waiting_scans = 0  # scans seen while uninitialized with no confirmed network output
        self._rejected = 0  # accepted network outputs the scan did not confirm, while uninitialized

    @property
    def status(self) -> str:
        """'uninitialized' | 'tracking' | 'lost' | 'recovering'."""
        return self.status_machine.status

    @classmethod
    def from_config(cls, map_path, run_dir=None, config=None, seed: int = 0,
                    mc_samples: int | None = None, runtime: str = "torch") -> HybridLocalizer:
        """Build from a map YAML (or grid), a trained run folder (or None: MCL only) and a config.

        ``config``: a config file path, a mapping or a :class:`hybridloc.schema.Config` with ``mcl:`` and
        ``hybrid:`` sections (:mod:`hybridloc.schema`); None reads the shipped ``configs/hybrid/default.yaml``,
        the same default as ``hybridloc replay`` and ``kidnap``. ``runtime``: ``torch`` or ``onnx`` (RUN/model.onnx
        through onnxruntime, no torch: :mod:`hybridloc.net.runtime`).
        """
        from hybridloc.schema import load_config

        grid = map_path if isinstance(map_path, OccupancyGrid) else load_map(map_path)
        cfg = load_config(config)
        predictor = gate = lidar = None
        if run_dir is not None:
            from hybridloc.net import Gate, load_predictor

            kw = {} if mc_samples is None else {"mc_samples": mc_samples}
            predictor = load_predictor(run_dir, runtime, seed=seed, **kw)
            gate = Gate.load(run_dir, percentile=cfg.hybrid.gate.percentile)
            lidar = predictor.lidar
        return cls(grid, predictor, gate, lidar, cfg.mcl, cfg.hybrid, np.random.default_rng(seed))

    # ------------------------------------------------------------------ public API
    def initialize(self, pose, cov, reason: str = "init: given pose", mixture=None) -> None:
        """(Re-)initialize the particles as a Gaussian (mean (3,), cov (3, 3)), clipped to free space; with
        ``mixture`` = (means, covs, weights) over several Gaussians instead (``pose`` is then the record's)."""
        pose = np.asarray(pose, dtype=np.float64)
        cov = np.asarray(cov, dtype=np.float64)
        if pose.shape != (3,) or not np.all(np.isfinite(pose)):
            raise InputError(f"initialize: pose must be 3 finite numbers, got {pose}")
        if cov.shape != (3, 3) or not np.all(np.isfinite(cov)):
            raise InputError(f"initialize: cov must be a finite 3x3 matrix, got shape {cov.shape}")
        if mixture is None:
            self.mcl.init_gaussian(pose, cov, n=self.params.init.particles)  # also resets the lost detector
        else:
            self.mcl.init_gaussian_mixture(*mixture, n=self.params.init.particles)
        self._started(reason, pose.tolist(), self.params.move.steps)

    def _started(self, reason: str, pose, moves: int) -> None:
        """The bookkeeping of every (re-)initialization: status, reason, resample-move steps, event."""
        self.status_machine.reinitialized()
        self.reason = reason
        self._moves_left = moves
        for part in (self.switch, self.held, self.search):
            part.reset()
        self.events.append({"step": self.n_steps, "reason": reason, "pose": pose})

    def step(self, img, scan, odom, stamp: float | None = None) -> HybridEstimate:
        """Process one frame.

        Args:
            img: (H, W, 3) uint8 RGB image, or None (no camera this frame: the network runs scan-only if
                its mode allows, else it is skipped; flag ``no_image``).
            scan: a :class:`Scan` or (B,) ranges for this localizer's LiDAR, or None (predict only; flag
                ``no_scan``). NaN/inf/out-of-range beams are "no return".
            odom: (3,) cumulative odometry pose. Non-finite odometry is not applied (flag ``bad_odom``);
                jumps are flagged by the motion model (``odom_jump``).
            stamp: time (s), carried into the Estimate.

        Returns:
            HybridEstimate with pose, covariance, status, reason and per-stage ``timings_ms``.
        """
        flags: list[str] = []
        scan, odom = self._inputs(scan, odom, flags)
        t0 = time.perf_counter()
        net = None
        if self.predictor is not None and self.n_steps % self.params.network_every == 0:
            net = self._run_network(img, scan, flags)
        return self._step(scan, odom, net, stamp, flags, {"network_ms": (time.perf_counter() - t0) * 1e3})

    def update(self, scan, odom, network: NetworkOutput | None, stamp: float | None = None) -> HybridEstimate:
        """:meth:`step` with a precomputed network output (or None: no network output this frame)."""
        flags: list[str] = []
        scan, odom = self._inputs(scan, odom, flags)
        self._fed_network = True
        return self._step(scan, odom, self._checked(network, flags), stamp, flags, {"network_ms": 0.0})

    # ------------------------------------------------------------------ the step
    def _step(self, scan, odom, net, stamp, flags, timings) -> HybridEstimate:
        self.n_steps += 1
        if not self.status_machine.initialized and not self._cold_start(scan, net, flags):
            if odom is not None:
                self.mcl.predict(odom)  # keeps the odometry reference current
            reason = ("no network: call initialize()" if self.predictor is None and not self._fed_network
                      else "waiting for an accepted network pose" if "network_start_rejected" not in flags
                      else self.reason)
            return uninitialized_estimate(self.grid.bounds, reason, net, flags, timings, stamp)
        comps = None if net is None else self._components(net)
        n = self.params.network  # the network measurement (poses (N, 3) -> log-likelihoods) of an accepted output
        netll = network_loglik(comps, n.outlier_eps, self.log_uniform) if net and net.accepted and n.enabled else None
        t1 = time.perf_counter()
        est = self._filter(scan, odom, net, comps, netll, timings)
        timings["filter_ms"] = (time.perf_counter() - t1) * 1e3
        t1 = time.perf_counter()
        est = self._check_lost(est, net, comps, netll, scan, flags)
        self._last_est, self._last_est_odom = est, None if odom is None else odom.copy()
        timings["lost_check_ms"] = (time.perf_counter() - t1) * 1e3
        timings["total_ms"] = timings["network_ms"] + timings["filter_ms"] + timings["lost_check_ms"]
        timings.update({f"filter.{k}": v for k, v in (est.timings_ms or {}).items()})
        return report(est, self.status, self.reason, net, flags, timings, stamp)

    def _inputs(self, scan, odom, flags) -> tuple[Scan | None, np.ndarray | None]:
        """The frame's scan (None: flag ``no_scan``) and odometry (None: flag ``no_odom`` / ``bad_odom``)."""
        if scan is None:
            flags.append("no_scan")
        else:
            scan = as_scan(scan, self.lidar)
            if not scan.valid.any():
                flags.append("no_valid_beams")
        if odom is None:
            flags.append("no_odom")
        else:
            odom = as_odometry(odom)
            if odom is None:
                flags.append("bad_odom")
            else:
                self._odom = odom
        return scan, odom

    def _run_network(self, img, scan: Scan | None, flags) -> NetworkOutput | None:
        """The predictor's output for this frame and the gate's verdict (None if it cannot run)."""
        if scan is None:
            return None
        mode = getattr(self.predictor, "mode", "fusion")
        if img is None and mode != "scan":
            flags.append("no_image")
            return None
        ranges = np.where(scan.valid, scan.ranges, np.nan).astype(np.float32)
        pred = self.predictor.predict(None if mode == "scan" else img, ranges)
        if not is_finite_prediction(pred):
            flags.append("bad_network_output")  # a non-finite pose or uncertainty: dropped this step
            return None
        if not (self.params.gate.enabled and self.gate is not None):
            return NetworkOutput(pred, True)
        modes = self.gate.accepted_modes(pred) if hasattr(self.gate, "accepted_modes") else None
        return NetworkOutput(pred, bool(self.gate.accept(pred)), modes)

    def _checked(self, net: NetworkOutput | None, flags) -> NetworkOutput | None:
        if net is not None and not is_finite_prediction(net.prediction):
            flags.append("bad_network_output")
            return None
        if net is not None and not self.params.gate.enabled and (not net.accepted or net.modes is not None):
            return NetworkOutput(net.prediction, True)  # the no-gate ablation accepts every output, every mode
        return net

    def _cold_start(self, scan: Scan | None, net: NetworkOutput | None, flags) -> bool:
        """Initialize from the first accepted network output the scan confirms (``init.verify``); uniformly
        after ``init.uniform_after`` scans without one (none accepted, or none confirmed). True once
        initialized."""
        ip = self.params.init
        has_scan = scan is not None and scan.valid.any()
        if net is not None and net.accepted:
            if not (ip.verify and has_scan and self._odom is not None):
                self._initialize_from(net)
                return True
            lf = self.mcl.field_for(self.lidar.range_max_m)
            fit = self.switch.best_of_components(self._components(net), lf.fit_function(scan, self.lidar.mount_pose))[1]
            level = lf.fit_level(self.mcl_params.lost.fit_fraction)
            if fit >= level:
                self._initialize_from(net, f" (verified: a refined hypothesis fits the scan at {fit:.2f} per beam, "
                                           f"lost level {level:.2f})")
                return True
            flags.append("network_start_rejected")
            self._rejected += 1
            self.reason = (f"waiting for an accepted network pose the scan confirms (u_p={net.prediction.u_p:.3g} m2: "
                           f"best refined fit {fit:.2f} < lost level {level:.2f} per beam)")
        self._waiting_scans += int(has_scan)
        if ip.uniform_after > 0 and self._waiting_scans >= ip.uniform_after:
            why = f", {self._rejected} accepted but not confirmed by the scan" if self._rejected else ""
            self._initialize_uniform(f"init: uniform over free space (no confirmed network output in "
                                     f"{self._waiting_scans} scans{why})")
            return True
        return False

    def _initialize_uniform(self, reason: str) -> None:
        """``init.particles`` particles uniform over free space, with whole scans (no tempering: in the soak's mirror
        room it tracked the mirror pose longer in 2 of 4 uniform starts; docs/hybrid_params.md)."""
        self.mcl.init_uniform(n=self.params.init.particles, temper=False)
        self._started(reason, None, 0)  # no resample-move: the cloud is not around one hypothesis

    def _initialize_from(self, net: NetworkOutput, note: str = "") -> None:
        """Spread the particles over the accepted network output (over its accepted modes, by weight)."""
        ip, pred = self.params.init, net.prediction
        parts = net.components()
        covs = [prediction_covariance(m, ip.inflation, ip.pos_std_floor_m, ip.yaw_std_floor_rad) for m, _ in parts]
        modes = "" if len(parts) == 1 else f", {len(parts)} modes"
        reason = f"init: first accepted network pose (u_p={pred.u_p:.3g} m2{modes}){note}"
        if len(parts) == 1:
            self.initialize(pred.pose, covs[0], reason=reason)
            return
        self.initialize(pred.pose, covs[0], reason=reason,
                        mixture=([np.asarray(m.pose, np.float64) for m, _ in parts], covs, [w for _, w in parts]))

    def _components(self, net: NetworkOutput) -> list:
        """[(pose (3,), Σ (3, 3), weight)] of the network measurement, the mixture proposal, the disagreement
        test and the switch check: the top mode alone, or a mixture network's accepted modes."""
        n = self.params.network
        return [(np.asarray(m.pose, dtype=np.float64),
                 prediction_covariance(m, 1.0, n.pos_std_floor_m, n.yaw_std_floor_rad) * n.cov_inflation, w)
                for m, w in net.components()]

    def _filter(self, scan, odom, net, comps, netll, timings) -> Estimate:
        """Motion update, mixture proposal, scan update, network measurement ``netll``, resampling; resample-move."""
        proposal = None
        if net is not None:
            tracking = self.status == "tracking"
            phi = injection_fraction(self.params.injection, net.accepted, tracking, comps, self._last_est,
                                     self.lost.params.disagree_mahalanobis)
            if phi > 0:
                proposal = partial(self.proposal.apply, self.mcl, comps, phi)
        if scan is None:
            if odom is not None:
                self.mcl.predict(odom)
            return self.mcl.estimate()
        o = odom if odom is not None else self._odom
        est = self.mcl.update(o, scan, proposal=proposal, measurement=netll) if o is not None \
            else self.mcl.estimate()
        return self._move(est, odom, timings)

    def _move(self, est: Estimate, odom, timings) -> Estimate:
        """Resample-move while steps are left; a jump of the estimate restarts the count."""
        mp = self.params.move
        if self._jumped(est, odom):
            self._moves_left = mp.steps
        if self._moves_left > 0 and mp.iterations > 0:
            self._moves_left -= 1
            t2 = time.perf_counter()
            if self.mcl.move(mp.iterations, mp.pos_std_m, mp.yaw_std_rad):
                est = self.mcl.estimate()
            timings["move_ms"] = (time.perf_counter() - t2) * 1e3
        return est

    def _carried(self, odom) -> np.ndarray | None:
        """(3,) the previous step's estimate (cluster mean) carried by odometry to ``odom``, or None."""
        if self._last_est is None or self._last_est_odom is None or odom is None:
            return None
        return compose(self._last_est.cluster_pose, relative(self._last_est_odom, odom))

    def _jumped(self, est: Estimate, odom) -> bool:
        """True when the estimate lies more than ``move.jump_m`` from the previous one carried by odometry."""
        carried = self._carried(odom)
        return carried is not None and math.dist(est.cluster_pose[:2], carried[:2]) > self.params.move.jump_m

    def _check_lost(self, est: Estimate, net, comps, netll, scan, flags) -> Estimate:
        """Feed the lost detector (an output disagrees when every accepted mode does), run the switch check, the
        searched places and the held track, update the status."""
        self.status_machine.count_step()
        suspect_fit = scan is not None and self.lost.low_fit
        accepted = net is not None and net.accepted
        if accepted:
            self.lost.observe_network(min(mahalanobis(m, c, est.cluster_pose, est.cov) for m, c, _ in comps))
        suspect = suspect_fit or self.lost.disagreeing
        if scan is not None and scan.valid.any() and self._odom is not None:
            why = "scan fit" if suspect_fit else f"{self.lost.disagreements} disagreeing network poses"
            lf = self.mcl.field_for(self.lidar.range_max_m)
            votes = comps if accepted and may_vote(net.prediction) else None
            level = lf.fit_level(self.mcl_params.lost.fit_fraction)
            fits = lf.fit_function(scan, self.lidar.mount_pose)
            s = self.switch.check(fits, est.cluster_pose, est.fit, self._odom, comps if accepted else None, why, flags,
                                  votes=votes, est_cov=est.cov, level=level, suspect=suspect)
            s = self._searched_places(est, fits, level, suspect_fit, flags, s, netll)
            if s is None and self.params.switch.hold_jumps:
                s = self._held_track(est, fits, level)
            if s is not None:
                self.initialize(s.pose, self.switch.hypothesis_cov(), reason=s.reason())
                return self.mcl.estimate()
        self.status_machine.update(suspect, est.cov)
        return est

    def _searched_places(self, est: Estimate, fits, level: float, low_fit: bool, flags, switch, netll):
        """The global scan search (:mod:`~hybridloc.hybrid.search`): record the fit, follow the watched places on the
        scan and the network measurement ``netll`` (a PlaceWin, unless the switch check returned ``switch``), search
        where the fit is low or dropped and no hypothesis is pending (a named place: a scan hypothesis)."""
        dropped = self.search.dropped(est.fit, self.params.switch.margin)  # records every fit
        sw = self.params.switch
        if switch is not None:
            return switch
        win = self.search.follow(fits, est.cluster_pose, est.fit, self._odom, level, self.grid.is_free,
                                 [sw.confirm_jitter_m, sw.confirm_jitter_m, sw.confirm_jitter_rad], netll)
        if win is None and self.search.due((dropped or low_fit) and self.switch.pending is None):
            named = self.search.components(fits, est.fit, sw.margin, self.switch.hypothesis_cov(), self._odom)
            why = "scan fit" if low_fit else "scan fit dropped"
            self.switch.propose_scan(fits, est.cluster_pose, est.fit, self._odom, named, why, flags)
        return win

    def _held_track(self, est: Estimate, fits, level: float):
        """Hold the previous track when the estimate jumped away from a converged one, and take the jump back where
        that track beats the estimate on the scan (:mod:`~hybridloc.hybrid.held`): a TakeBack or None."""
        last = self._last_est
        if last is not None and position_spread(last.cov) <= self.params.status.converged_std_m:  # converged: a track
            self.held.observe(est.cluster_pose, self._carried(self._odom), self._odom)
        return self.held.check(fits, est.cluster_pose, est.fit, self._odom, level)
