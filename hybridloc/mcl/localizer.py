"""The Monte Carlo localizer: particles, motion update, likelihood-field scan update, resampling, KLD sampling,
augmented-MCL injection and the heaviest-cluster estimate (refined against the map, :mod:`~hybridloc.mcl.refine`).

Filter step (``update``): propagate -> reweight -> normalize -> maybe resample -> estimate, run when the
odometry has moved more than ``update_min_d_m`` / ``update_min_a_rad`` since the last filter step (as amcl;
the first scan after an initialization always runs). Between filter steps the reported pose is the last
estimate moved by the odometry since then. Each part it composes has its own module in :mod:`hybridloc.mcl`.
Conditions that do not raise are reported in ``Estimate.flags`` (:mod:`hybridloc.mcl.estimate`). Particles
stay inside the map: after every motion update x and y are clipped to its rectangle (walls: the scan's job).
"""

from __future__ import annotations

import math
import time
from functools import partial

import numpy as np

from hybridloc.errors import InputError
from hybridloc.geometry import compose, wrap_angle
from hybridloc.grid import OccupancyGrid
from hybridloc.mcl import initialization as initial
from hybridloc.mcl.anneal import GlobalAnneal
from hybridloc.mcl.augmented import AugmentedTracker
from hybridloc.mcl.cluster import heaviest_cluster
from hybridloc.mcl.estimate import UNINITIALIZED_COV, Estimate
from hybridloc.mcl.likelihood import LikelihoodField
from hybridloc.mcl.lost import LostDetector
from hybridloc.mcl.motion import move_particles
from hybridloc.mcl.move import resample_move
from hybridloc.mcl.odometry import OdometryTracker
from hybridloc.mcl.params import MCLParams
from hybridloc.mcl.refine import refine_estimate
from hybridloc.mcl.resampling import RESAMPLERS, normalize_weights, resample_set
from hybridloc.mcl.scanodom import ScanOdometry
from hybridloc.sensors import LidarSpec, Scan, check_scan

__all__ = ["MonteCarloLocalizer", "Estimate"]


class MonteCarloLocalizer:
    """Occupancy-grid MCL with a likelihood-field scan model.

    Args:
        grid: the map.
        params: :class:`~hybridloc.mcl.MCLParams` (defaults if None).
        rng: the one ``numpy.random.Generator`` every random draw of this localizer uses.
        lidar: the sensor description; gives the mounting pose and the beam count that scans are
            checked against (InputError on mismatch). Without it scans are used as they come and
            the sensor sits at the robot origin.

    Attributes:
        lost: the :class:`~hybridloc.mcl.lost.LostDetector` (fed the fit of every estimate).
    """

    def __init__(self, grid: OccupancyGrid, params: MCLParams | None = None,
                 rng: np.random.Generator | None = None, lidar: LidarSpec | None = None):
        if not isinstance(grid, OccupancyGrid):
            raise InputError(f"grid: expected an OccupancyGrid, got {type(grid).__name__}")
        if not isinstance(rng, np.random.Generator):
            raise InputError("rng: pass a numpy.random.Generator (e.g. np.random.default_rng(seed))")
        self.grid = grid
        self.params = params or MCLParams()
        self.rng = rng
        self.lidar = lidar
        self._mount = tuple(lidar.mount_pose) if lidar is not None else (0.0, 0.0, 0.0)
        self._fields: dict[float, LikelihoodField] = {}
        if lidar is not None:
            self.field_for(lidar.range_max_m)
        x0, y0, x1, y1 = grid.bounds
        self._lo = np.array([x0, y0])
        self._hi = np.array([x1, y1]) - 1e-6 * grid.resolution
        self._poses, self._log_w = np.zeros((0, 3)), np.zeros(0)
        self._spare: np.ndarray | None = None  # the resampler's output buffer (double buffering)
        self.odometry = OdometryTracker(self.params.motion)
        self.augmented = AugmentedTracker(self.params.augmented)
        self.lost = LostDetector(self.params.lost)
        self.anneal = GlobalAnneal(self.params.anneal_ess_fraction)  # tempering of a global start's first scans
        self.scan_odometry = ScanOdometry(self.params.scan_odometry, self._mount)  # the second motion source
        self._stamp_last, self._force, self._reason = None, False, None  # last scan stamp (s), forced step, why
        self._flags, self._timings, self._est = [], {}, None  # of the latest call; the last step's Estimate
        self._ess, self._fit, self._injected = 0.0, 0.0, 0
        self._w, self._w_ess, self._w_of = np.empty(0), 0.0, None  # cached weights of a log-weight array
        self._last_endpoints: tuple[LikelihoodField, np.ndarray] | None = None

    # ------------------------------------------------------------------ state
    @property
    def poses(self) -> np.ndarray:
        """(N, 3) particle poses (read-only view of the filter's array, moved in place: copy to keep)."""
        v = self._poses.view()
        v.flags.writeable = False
        return v

    @property
    def log_weights(self) -> np.ndarray:
        """(N,) normalized log-weights (log-sum-exp = 0; read-only view)."""
        v = self._log_w.view()
        v.flags.writeable = False
        return v

    @property
    def n(self) -> int:
        """Current particle count N."""
        return int(self._poses.shape[0])

    initialized = property(lambda self: self.n > 0, doc="True once particles exist.")

    def field_for(self, range_max_m: float) -> LikelihoodField:
        """The likelihood field for a sensor range (built once per map and range, then cached)."""
        key = float(range_max_m)
        if key not in self._fields:
            self._fields[key] = LikelihoodField(self.grid, self.params.likelihood, key)
        return self._fields[key]

    # ------------------------------------------------------------------ initialization
    def _n(self, n) -> int:
        return initial.particle_count(self.params.n_particles if n is None else n)

    def _set(self, poses: np.ndarray, log_w: np.ndarray | None, reason: str, temper: bool = False) -> None:
        self._poses = np.ascontiguousarray(poses, dtype=np.float64)
        self._poses[:, 2] = wrap_angle(self._poses[:, 2])
        self._log_w = np.full(self.n, -math.log(self.n)) if log_w is None else np.asarray(log_w, float)
        self._normalize()
        self._reason, self._force, self._est = reason, True, None
        self.lost.reset()
        self.augmented.reset()
        (self.anneal.start if temper else self.anneal.stop)()  # only a global start is tempered
        self._ess = self.n_eff()

    def init_gaussian(self, mean, cov, n: int | None = None) -> None:
        """Spread n particles as N(mean (3,), cov (3, 3)), full covariance (x-θ terms kept).

        Draws that fall outside free space are redrawn (up to 20 rounds), then replaced by copies
        of accepted draws; if none is free, they are kept, clipped to the map bounds.
        """
        poses = initial.gaussian_free_poses(self.grid, self.rng, mean, cov, self._n(n))
        poses[:, :2] = np.clip(poses[:, :2], self._lo, self._hi)
        self._set(poses, None, "init_gaussian")

    def init_gaussian_mixture(self, means, covs, weights, n: int | None = None) -> None:
        """Spread n particles over Gaussians (means (K, 3), covs (K, 3, 3)) in proportion to ``weights`` (K,)
        (:func:`~hybridloc.mcl.initialization.mixture_free_poses`), clipped to the map bounds."""
        poses = initial.mixture_free_poses(self.grid, self.rng, means, covs, weights, self._n(n))
        poses[:, :2] = np.clip(poses[:, :2], self._lo, self._hi)
        self._set(poses, None, "init_gaussian")

    def init_uniform(self, n: int | None = None, temper: bool = True) -> None:
        """Global localization: n particles uniform over free space (area-uniform, θ uniform); ``temper``: the first
        scans are tempered (``anneal_ess_fraction``, :mod:`hybridloc.mcl.anneal`), False: taken whole."""
        self._set(initial.uniform_free_poses(self.grid, self.rng, self._n(n), self.params.init_clearance_m), None,
                  "init_uniform", temper)

    def propose(self, poses, log_weights) -> None:
        """Replace the particle set by a proposal step's output (same count), keeping the filter state (the hybrid's
        mixture proposals): unlike :meth:`inject` nothing is reset (w_slow / w_fast, the update schedule, ``reason``).
        Poses (N, 3) must be finite; they are clipped to the map. Log-weights (N,) are normalized (NaN as -inf)."""
        if log_weights is None:
            raise InputError("propose: log_weights (N,) are required")
        p, lw = initial.particles_in(poses, log_weights, "propose", n=self.n)
        initial.clip_wrap(p, self._lo, self._hi)
        self._poses, self._log_w = p, lw
        self._normalize()

    def inject(self, poses, log_weights=None, replace: bool = False) -> None:
        """Add particles (M, 3) with log-weights (M,) in the units of :attr:`log_weights` (default: the mean current
        weight, log(1/N)), or with ``replace=True`` make them the set (default: uniform weights). Poses are clipped to
        the map bounds. The count returns to the target at the next resampling."""
        p, lw = initial.particles_in(poses, log_weights, "inject")
        p[:, :2] = np.clip(p[:, :2], self._lo, self._hi)
        if replace or not self.initialized:
            self._set(p, lw, "inject")
            return
        lw = np.full(p.shape[0], -math.log(self.n)) if lw is None else lw
        self._poses = np.concatenate([self._poses, p])
        self._poses[:, 2] = wrap_angle(self._poses[:, 2])
        self._log_w = np.concatenate([self._log_w, lw])
        self._normalize()
        self._reason = "inject"
        self._ess = self.n_eff()

    # ------------------------------------------------------------------ motion
    def _update_due(self) -> bool:
        if not self.initialized:
            self._flag("uninitialized")
            return False
        return self._force or self.odometry.due()

    def _propagate(self, scan: Scan | None = None) -> None:
        od, mp = self.odometry, self.params
        if self.n and od.moved():  # the wheels and scan odometry (:mod:`hybridloc.mcl.scanodom`), in place
            move_particles(self._poses, od.reference, od.latest, mp.motion, self.rng, self._lo, self._hi,
                           self.scan_odometry.step(scan, od.reference, od.latest), mp.scan_odometry.fraction)
        od.advance()

    def predict(self, odom) -> None:
        """Motion update only: move the particles by the odometry since the last step (no thresholds)."""
        self._begin()
        if self.odometry.accept(odom, self._flag):
            self._propagate()

    # ------------------------------------------------------------------ measurements
    def _scan_field(self, scan: Scan) -> LikelihoodField:
        rmax = self.lidar.range_max_m if self.lidar is not None else scan.range_max
        if not (math.isfinite(rmax) and rmax > 0):
            raise InputError(f"scan.range_max must be finite and > 0, got {rmax}")
        return self.field_for(rmax)

    def correct(self, scan: Scan) -> None:
        """Scan update: add the likelihood-field log-likelihood of every particle, then normalize."""
        scan = check_scan(scan, self.lidar)
        if not self.initialized:
            self._flag("uninitialized")
            return
        lf = self._scan_field(scan)
        e = lf.endpoints(scan, self._mount)
        self._last_endpoints = (lf, e)
        if e.shape[0] == 0:
            self._flag("no_valid_beams")
            return
        w = lf.scan_weight(e)
        ll = lf.log_likelihood_endpoints(self._poses, e, weight=w)
        self.augmented.update(self._log_w, ll, w * e.shape[0])
        self._log_w = self._log_w + self.anneal.apply(self._log_w, ll, self._flag)
        self._normalize()
        self._force = False

    def reweight(self, log_lik) -> None:
        """Extra measurement update: log-weights += log_lik (N,) (e.g. the network pose), normalize."""
        ll = initial.floats(log_lik, "reweight: log_lik")
        if ll.shape != (self.n,):
            raise InputError(f"reweight: log_lik must have shape ({self.n},), got {ll.shape}")
        if np.isnan(ll).any():
            self._flag("nan_log_lik")
            ll = np.where(np.isnan(ll), -np.inf, ll)
        self._log_w = self._log_w + ll
        self._normalize()

    def move(self, iterations: int = 2, pos_std_m: float = 0.05, yaw_std_rad: float = 0.02) -> int:
        """Resample-move on the last scan (:mod:`hybridloc.mcl.move`): resample to equal weights, then ``iterations``
        random-walk Metropolis–Hastings steps per particle (steps of ``pos_std_m`` / ``yaw_std_rad``) to the last
        :meth:`correct`'s scan likelihood (beam_weight applied), off-free-space proposals refused: accepted moves."""
        lf_e = self._last_endpoints
        if not self.initialized or lf_e is None or lf_e[1].shape[0] == 0 or iterations < 1:
            return 0
        lf, e = lf_e
        target = partial(lf.log_likelihood_endpoints, endpoints_m=e, weight=lf.scan_weight(e))
        pick, std = RESAMPLERS[self.params.resampling.method], np.array([pos_std_m, pos_std_m, yaw_std_rad])
        self._poses, accepted = resample_move(self._poses, self._weights()[0], pick, self.rng, target,
                                              self.grid.is_free, iterations, std)
        self._set_uniform()
        self._ess = float(self.n)
        self._flag("moved")
        self._refresh_estimate(same_step=True)
        return accepted

    def _normalize(self) -> None:
        self._log_w, total, self._w, self._w_ess = normalize_weights(self._log_w)
        self._w_of = self._log_w  # the weights belong to this log-weight array (replaced whenever it changes)
        if total == -np.inf and self.n:
            self._flag("all_weights_-inf")
            self._reason = "all_weights_-inf"

    def _set_uniform(self) -> None:
        """Equal weights (after a resampling), with their cached linear weights."""
        self._log_w = self._w_of = np.full(self.n, -math.log(self.n))
        self._w, self._w_ess = np.full(self.n, 1.0 / self.n), float(self.n)

    def _weights(self) -> tuple[np.ndarray, float]:
        """(weights (N,) summing to 1, ESS) of the log-weights: cached by the normalization that made them."""
        if self._w_of is not self._log_w:
            _, _, self._w, self._w_ess = normalize_weights(self._log_w)
            self._w_of = self._log_w
        return self._w, self._w_ess

    def inject_probability(self) -> float:
        """Augmented MCL: max(0, 1 - w_fast / w_slow), capped at ``augmented.max_inject_fraction`` (0 when off)."""
        return self.augmented.inject_probability()

    # ------------------------------------------------------------------ resampling
    def n_eff(self) -> float:
        """Effective sample size 1 / Σ w² of the current weights."""
        return self._weights()[1]

    def resample(self) -> None:
        """Resample now (KLD-adapted count if enabled; augmented-MCL injection if enabled)."""
        poses, self._injected = resample_set(
            self._poses, self._weights()[0], self.rng, self.params.resampling.method, self.params.n_particles,
            self.params.kld if self.params.kld.enabled else None, self.inject_probability(),
            lambda k: initial.uniform_free_poses(self.grid, self.rng, k, self.params.augmented.clearance_m),
            out=self._spare)
        if self._injected:
            self._flag("injected")  # w_slow / w_fast are kept (PR table 8.3; amcl zeroes them here)
        # double buffer: the old set is the next resampling's output (``poses`` is a view that changes: copy to keep)
        self._spare, self._poses = self._poses, np.ascontiguousarray(poses)
        self._set_uniform()
        self._flag("resampled")

    def _maybe_resample(self) -> None:
        self._ess = self.n_eff()
        if (self._ess < self.params.resampling.ess_fraction * self.n or self.inject_probability() > 0
                or (not self.params.kld.enabled and self.n != self.params.n_particles)):
            self.resample()
        else:
            self._injected = 0

    # ------------------------------------------------------------------ estimate
    def _refresh_estimate(self, same_step: bool = False) -> None:
        """Recompute the Estimate and feed its fit to the lost detector; ``same_step=True`` (a second
        refresh within the same filter step) re-judges that step instead of counting another one."""
        cp = self.params.cluster
        c = heaviest_cluster(self._poses, self._weights()[0], cp.bin_xy_m, cp.bin_theta_rad)
        self._fit = self.fit_at(c.pose)
        lf = self._last_endpoints[0] if self._last_endpoints is not None else None  # no scan yet: no fit to judge
        level = -math.inf if lf is None else lf.fit_level(self.params.lost.fit_fraction)
        self.lost.observe_fit(self._fit, level, same_step=same_step)
        self.anneal.observe_cluster(c.weight, lf is not None and self._fit >= level)  # converged: plain MCL
        self.anneal.observe_count(self.n, self.params.kld.min_particles if self.params.kld.enabled else None)
        if self.lost.low_fit:
            status = "lost"
        elif (self._injected > 0 and self.inject_probability() > self.params.augmented.recovering_p) or c.weight < 0.5:
            status = "recovering"
        else:
            status = "tracking"
        scan = None if self._force else self._last_endpoints  # none since a (re-)initialization: not aligned
        self._est = Estimate(refine_estimate(c.pose, scan, self.grid, self.params), c.cov, status,
                             self.n, self._ess, self._fit, self._reason, cluster_weight=c.weight, cluster_pose=c.pose)

    def fit_at(self, pose) -> float:
        """Mean per-beam log-likelihood (beam_weight not applied) of the last scan at a pose (3,)."""
        return float(self.fits_at(np.asarray(pose, dtype=np.float64).reshape(1, 3))[0])

    def fits_at(self, poses) -> np.ndarray:
        """:meth:`fit_at` for poses (N, 3): (N,) mean per-beam log-likelihoods of the last scan."""
        poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
        lf_e = self._last_endpoints
        if lf_e is None or lf_e[1].shape[0] == 0:
            return np.full(poses.shape[0], self._fit)
        lf, e = lf_e
        return lf.mean_log_likelihood_endpoints(poses, e)

    def estimate(self) -> Estimate:
        """The current estimate: the last filter step's cluster estimate moved by the odometry since."""
        flags, timings = tuple(dict.fromkeys(self._flags)), dict(self._timings)
        if not self.initialized:
            return Estimate(np.zeros(3), UNINITIALIZED_COV.copy(), "uninitialized", 0, 0.0, 0.0, self._reason,
                            flags, timings, self._stamp_last)
        if self._est is None:
            self._refresh_estimate()
        e = self._est
        pose, mean = e.pose, e.cluster_pose
        if self.odometry.reference is not None and self.odometry.latest is not None:
            d = self.odometry.pending()
            pose, mean = compose(e.pose, d), compose(mean, d)
        return Estimate(pose.copy(), e.cov.copy(), e.status, self.n, e.ess, e.fit, self._reason, flags, timings,
                        self._stamp_last, e.cluster_weight, mean.copy())

    # ------------------------------------------------------------------ the filter step
    def _flag(self, name: str) -> None:
        self._flags.append(name)

    def _begin(self, scan: Scan | None = None) -> bool:
        """Start a call: clear flags and timings; False (flag) if the scan goes back in time."""
        self._flags, self._timings = [], {}
        if scan is None:
            return True
        check_scan(scan, self.lidar)
        st = scan.stamp
        if st is not None and not (isinstance(st, (int, float, np.floating, np.integer)) and math.isfinite(st)):
            self._flag("invalid_stamp")  # NaN / inf / non-number: the time check is skipped for this scan
            st = None
        if st is not None and self._stamp_last is not None and st < self._stamp_last:
            self._flag("time_backwards")
            return False
        if st is not None:
            self._stamp_last = float(st)
        return True

    def _timed(self, name: str, fn, *args) -> None:
        t0 = time.perf_counter()
        fn(*args)
        self._timings[name] = (time.perf_counter() - t0) * 1e3

    def update(self, odom, scan: Scan, proposal=None, measurement=None) -> Estimate:
        """One filter step from the cumulative odometry pose (3,) and a scan: returns the Estimate.

        Optional hooks (used by the hybrid localizer): ``proposal()`` runs after the motion update
        (e.g. to :meth:`propose` particles), ``measurement(poses (N, 3)) -> log_lik (N,)`` is an extra
        measurement applied after the scan update.
        """
        if self._begin(scan) and self.odometry.accept(odom, self._flag) and self._update_due():
            self._timed("motion", self._propagate, scan)
            if proposal is not None:
                self._timed("inject", proposal)
            self._timed("scan", self.correct, scan)
            if measurement is not None:
                self._timed("network", lambda: self.reweight(measurement(self.poses)))
            self._timed("resample", self._maybe_resample)
            self._timed("estimate", self._refresh_estimate)
        return self.estimate()
