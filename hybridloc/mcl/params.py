"""Parameters of the Monte Carlo localizer, one dataclass per model (units in the names).

Each field's docstring gives the symbol of Probabilistic Robotics (Thrun, Burgard, Fox 2005;
"PR") or of the ROS amcl parameter it corresponds to. YAML files in ``configs/mcl/`` are read with
:func:`hybridloc.config.load_params` (``load_params(MCLParams, "configs/mcl/default.yaml")``);
nested sections map to the nested dataclasses.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from hybridloc.errors import ConfigError
from hybridloc.mcl.lost import LostParams

__all__ = [
    "MotionParams",
    "LikelihoodFieldParams",
    "ResamplingParams",
    "KLDParams",
    "AugmentedParams",
    "ClusterParams",
    "LostParams",
    "ScanOdometryParams",
    "MCLParams",
]

RESAMPLERS = ("systematic", "stratified", "residual", "multinomial")
FIELD_STORAGES = ("float32", "uint16", "uint8")
SCAN_BACKENDS = ("numba", "torch")


def _check(cond: bool, where: str, msg: str) -> None:
    if not cond:
        raise ConfigError(f"{where}: {msg}")


def _finite_nonneg(obj, names: tuple[str, ...], where: str) -> None:
    for n in names:
        v = getattr(obj, n)
        _check(isinstance(v, (int, float)) and math.isfinite(v) and v >= 0, f"{where}.{n}",
               f"must be a finite number >= 0, got {v!r}")


@dataclass
class MotionParams:
    """Odometry motion model (PR table 5.6, sample_motion_model_odometry) and update thresholds.

    Attributes:
        alpha1: rotation noise from rotation (PR alpha_1, amcl ``odom_alpha1``), rad²/rad².
        alpha2: rotation noise from translation (PR alpha_2, ``odom_alpha2``), rad²/m².
        alpha3: translation noise from translation (PR alpha_3, ``odom_alpha3``), m²/m².
        alpha4: translation noise from rotation (PR alpha_4, ``odom_alpha4``), m²/rad².
        noise_step_m / noise_step_rad: the alphas describe steps up to this long (m) / this much turn
            (rad); over longer steps the odometry errors of successive such pieces add up independently,
            so the variance grows linearly instead of with the square of the step (each squared term x² of
            PR table 5.6 becomes |x|·min(|x|, step)). The noise then stays sane when scans are far apart
            (a log that stores a scan every metre) without changing it where steps are short.
            ``inf`` is the book's model.
        outlier_fraction / outlier_scale: the share of particles (drawn anew each step) whose noise is
            ``outlier_scale`` times wider (0 = the book's Gaussian, the default: gross odometry errors are
            met by :class:`ScanOdometryParams`, the scans' own measure of the motion).
        update_min_d_m: travelled distance that triggers a filter update (amcl ``update_min_d``).
        update_min_a_rad: rotation that triggers a filter update (amcl ``update_min_a``).
        max_step_d_m: an odometry step translating more than this (m) between two consecutive odometry
            poses is a jump (a spike, or a reset far from the odometry origin): it is not applied and the
            Estimate carries ``odom_jump``. Every turn is applied: a robot may turn around between two
            stored scans (a rule that dropped turns over 2 rad lost a real log's track for good), and
            logged odometry often comes in bursts, so no speed can be judged from the stamps.
    """

    alpha1: float = 0.2
    alpha2: float = 0.2
    alpha3: float = 0.2
    alpha4: float = 0.2
    noise_step_m: float = 0.25
    noise_step_rad: float = 0.25
    outlier_fraction: float = 0.0
    outlier_scale: float = 5.0
    update_min_d_m: float = 0.05
    update_min_a_rad: float = 0.05
    max_step_d_m: float = 5.0

    def __post_init__(self):
        _finite_nonneg(self, ("alpha1", "alpha2", "alpha3", "alpha4", "update_min_d_m", "update_min_a_rad"),
                       "motion")
        _check(self.noise_step_m > 0 and self.noise_step_rad > 0, "motion.noise_step_m/noise_step_rad",
               "must be > 0 (inf: the book's model)")
        _check(0 <= self.outlier_fraction < 1 and self.outlier_scale >= 1, "motion.outlier_fraction/outlier_scale",
               "need 0 <= outlier_fraction < 1 and outlier_scale >= 1")
        _check(self.max_step_d_m > 0, "motion.max_step_d_m", "must be > 0")


@dataclass
class LikelihoodFieldParams:
    """Likelihood-field scan model (PR table 6.3) in the log domain.

    Attributes:
        z_hit: weight of the Gaussian hit term (PR z_hit, amcl ``laser_z_hit``): the share of beams that
            end on a mapped obstacle.
        z_rand: weight of the uniform random term (PR z_rand, ``laser_z_rand``): the share of beams the
            map does not explain (people, clutter, map changes). z_rand / span is the density floor and
            also the value of an off-map endpoint.
        random_term: the span of that uniform density: ``"distance"`` = 2 × max_distance_m, a density over
            the endpoint's distance to the nearest obstacle like the hit term, the same for every sensor
            (z_hit and z_rand are then the mixture's true shares); ``"range"`` = the sensor's range_max
            (the book's z_rand / z_max, which makes the floor 7x deeper for an 80 m LiDAR than for a 12 m
            one with the same z's).
        sigma_hit_m: std of the hit Gaussian (PR sigma_hit, ``laser_sigma_hit``), m.
        max_distance_m: distances are capped here (amcl ``laser_likelihood_max_dist``), m.
        max_beams: beams used per scan, subsampled evenly (amcl ``laser_max_beams``); 0 = all.
        beam_weight: every per-beam log-likelihood is multiplied by this (1 = the book's product of
            independent beams; < 1 tempers the over-confidence of correlated beams), on top of the
            tempering below.
        correlation_length_m: the scan is tempered by its effective number of independent beams: beams
            whose endpoints lie closer than this (m) to their neighbour's measure nearly the same thing
            (the same wall, the same map error), so a scan counts as N_eff = 1 + Σ min(1, gap / length)
            beams over its K used ones, and each beam's log-likelihood is weighted by min(1, N_eff / K).
            More beams then add accuracy, not confidence. 0 = every beam independent (the book). 0.75 m is
            where the range residuals of neighbouring beams stop being correlated on the Intel log
            (``hybridloc calibrate``; the simulator's independent noise gives a few cm).
        parallel_min_evals: None (the default): the single- or multi-threaded scan kernel is chosen per
            size by timing both on this machine (:mod:`hybridloc.threadchoice`; both give the same result
            bit for bit). An integer fixes the switch instead: updates with fewer particle × beam
            evaluations than this run single-threaded (0 = always multi-threaded).
        storage: how the per-cell log-likelihood is kept: ``"float32"`` (4 bytes a cell, the exact value),
            ``"uint16"`` (2 bytes; each beam within 3.8e-5 nats of the exact value at the defaults) or
            ``"uint8"`` (1 byte; within 0.0099 nats): codes spaced evenly from the off-map floor to the
            peak, (peak - floor) / (2 (2^bits - 1)) the bound per beam
            (:attr:`~hybridloc.mcl.likelihood.LikelihoodField.max_error_per_beam`). For big maps: a 34 M-cell
            field takes 136 MB as float32, 68 MB as uint16. The coded scan update is slower: 1.6 ms against
            0.9 ms at 10k particles x 60 beams on one thread (tiled intel map, shared 2-core machine), so
            float32 stays the default where memory allows.
        backend: ``"numba"`` (the default: the compiled CPU kernels) or ``"torch"``: the same scan update in
            PyTorch (:mod:`hybridloc.mcl.torch_field`), on ``device``; the same sums up to float round-off
            and endpoints within a few float32 ulps of a cell edge (0.1-0.4 % of the particles differ by more
            than 1e-3 in ``hybridloc bench mcl``).
        device: the torch device of the ``torch`` backend (``"cpu"``, ``"cuda"``, ``"cuda:1"``, ...).
    """

    z_hit: float = 0.95
    z_rand: float = 0.05
    random_term: str = "distance"
    sigma_hit_m: float = 0.2
    max_distance_m: float = 2.0
    max_beams: int = 180
    beam_weight: float = 1.0
    correlation_length_m: float = 0.75
    parallel_min_evals: int | None = None
    storage: str = "float32"
    backend: str = "numba"
    device: str = "cpu"

    def __post_init__(self):
        _finite_nonneg(self, ("z_hit", "z_rand", "beam_weight", "correlation_length_m"), "likelihood")
        _check(self.parallel_min_evals is None or (isinstance(self.parallel_min_evals, int)
                                                   and not isinstance(self.parallel_min_evals, bool)
                                                   and self.parallel_min_evals >= 0),
               "likelihood.parallel_min_evals",
               f"must be null (measured) or an integer >= 0, got {self.parallel_min_evals!r}")
        _check(self.z_rand > 0, "likelihood.z_rand", "must be > 0 (it is the log floor)")
        _check(self.random_term in ("distance", "range"), "likelihood.random_term",
               f"must be 'distance' or 'range', got {self.random_term!r}")
        _check(self.storage in FIELD_STORAGES, "likelihood.storage",
               f"must be one of {FIELD_STORAGES}, got {self.storage!r}")
        _check(self.backend in SCAN_BACKENDS, "likelihood.backend",
               f"must be one of {SCAN_BACKENDS}, got {self.backend!r}")
        _check(isinstance(self.device, str) and bool(self.device), "likelihood.device",
               f"must be a torch device name such as 'cpu' or 'cuda', got {self.device!r}")
        _check(self.sigma_hit_m > 0, "likelihood.sigma_hit_m", f"must be > 0, got {self.sigma_hit_m}")
        _check(self.max_distance_m > 0, "likelihood.max_distance_m", "must be > 0")
        _check(isinstance(self.max_beams, int) and self.max_beams >= 0, "likelihood.max_beams",
               f"must be an integer >= 0, got {self.max_beams!r}")


@dataclass
class ResamplingParams:
    """When and how to resample.

    Attributes:
        method: 'systematic' (low variance, PR table 4.4), 'stratified', 'residual' or 'multinomial'.
        ess_fraction: resample when ESS = 1 / Σ w² drops below this fraction of N (0 never, 1 always).
    """

    method: str = "systematic"
    ess_fraction: float = 0.5

    def __post_init__(self):
        _check(self.method in RESAMPLERS, "resampling.method", f"must be one of {RESAMPLERS}, got {self.method!r}")
        _check(0.0 <= self.ess_fraction <= 1.0, "resampling.ess_fraction", "must be in [0, 1]")


@dataclass
class KLDParams:
    """KLD-sampling (Fox 2003): adapt the particle count at each resampling.

    Attributes:
        enabled: off = fixed particle count ``MCLParams.n_particles``.
        min_particles / max_particles: bounds of the count (amcl ``min_particles``/``max_particles``).
        bin_x_m, bin_y_m, bin_theta_rad: histogram bin size (amcl uses 0.5 m, 0.5 m, 10°).
        epsilon: KL bound (amcl ``kld_err``), delta_quantile: 1 - δ (amcl ``kld_z`` = 0.99; here it is
            turned into the normal quantile z_{1-δ} = 2.326 as in Fox 2003, where amcl uses 0.99 as z).
    """

    enabled: bool = False
    min_particles: int = 500
    max_particles: int = 5000
    bin_x_m: float = 0.5
    bin_y_m: float = 0.5
    bin_theta_rad: float = math.radians(10.0)
    epsilon: float = 0.05
    delta_quantile: float = 0.99

    def __post_init__(self):
        _check(1 <= self.min_particles <= self.max_particles, "kld.min_particles/max_particles",
               f"need 1 <= min <= max, got {self.min_particles}, {self.max_particles}")
        _check(self.bin_x_m > 0 and self.bin_y_m > 0 and self.bin_theta_rad > 0, "kld.bin_*", "must be > 0")
        _check(0 < self.epsilon < 1 and 0.5 < self.delta_quantile < 1, "kld.epsilon/delta_quantile",
               "need 0 < epsilon < 1 and 0.5 < delta_quantile < 1")


@dataclass
class AugmentedParams:
    """Augmented MCL (PR table 8.3): random injection when short-term fit drops below long-term fit.

    Attributes:
        enabled: off by default (as in amcl, where recovery_alpha_* = 0).
        alpha_slow, alpha_fast: decay rates of w_slow and w_fast (PR alpha_slow, alpha_fast;
            amcl ``recovery_alpha_slow`` 0.001 and ``recovery_alpha_fast`` 0.1), 0 < slow << fast.
        clearance_m: injected poses are drawn uniformly over free cells at least this far from walls.
        max_inject_fraction: at most this fraction of the particles is replaced per resampling.
        recovering_p: the status is 'recovering' while the injection probability 1 - w_fast / w_slow
            is above this (in normal tracking it fluctuates between 0 and about 0.1).
    """

    enabled: bool = False
    alpha_slow: float = 0.001
    alpha_fast: float = 0.1
    clearance_m: float = 0.1
    max_inject_fraction: float = 0.5
    recovering_p: float = 0.25

    def __post_init__(self):
        _check(0 < self.alpha_slow < self.alpha_fast <= 1, "augmented.alpha_slow/alpha_fast",
               f"need 0 < alpha_slow < alpha_fast <= 1, got {self.alpha_slow}, {self.alpha_fast}")
        _check(0 <= self.max_inject_fraction <= 1, "augmented.max_inject_fraction", "must be in [0, 1]")


@dataclass
class ClusterParams:
    """Clustering of particles for the estimate: KLD-style bins joined into connected components.

    Attributes:
        bin_xy_m, bin_theta_rad: bin size of the cluster histogram (amcl's pf kd-tree uses 0.5 m, 10°).
        refine: report the cluster's mean refined by scan-to-map alignment (:mod:`hybridloc.mcl.refine`:
            Gauss–Newton on the map's distance field, within half a bin of the mean, never at a higher cost;
            the particles are not touched).
        refine_iterations: Gauss–Newton steps of that refinement at most.
    """

    bin_xy_m: float = 0.5
    bin_theta_rad: float = math.radians(10.0)
    refine: bool = True
    refine_iterations: int = 10

    def __post_init__(self):
        _check(self.bin_xy_m > 0 and self.bin_theta_rad > 0, "cluster.bin_*", "must be > 0")
        _check(isinstance(self.refine, bool), "cluster.refine", f"must be true or false, got {self.refine!r}")
        _check(isinstance(self.refine_iterations, int) and self.refine_iterations >= 1, "cluster.refine_iterations",
               f"must be an integer >= 1, got {self.refine_iterations!r}")


@dataclass
class ScanOdometryParams:
    """The scan-odometry motion source (:mod:`hybridloc.mcl.scanodom`).

    Attributes:
        enabled: match consecutive filter steps' scans and move a share of the particles by the result.
        fraction: share of the particles moved by each candidate (0.05: 3 candidates move 15 %).
        candidates: distinct peaks of the match kept per step.
        max_range_m: beams beyond this are not matched (far points carry heading error × range).
        resolution_m: the score raster's cell (m); the coarse search steps twice it, the fine one half it.
        sigma_m: the score kernel around each point (m).
        points: current-scan points scored (evenly taken from the valid beams); the previous scan's raster is
            drawn from at most three times as many.
        window_m / pad_m: the translation window's half-width: min(window_m, pad_m + 1.5 |wheel step|) (m).
        window_rad / pad_rad: the heading window's half-width around the wheel heading change:
            min(window_rad, pad_rad + |wheel turn| / 2) (rad); the coarse heading step is 0.025 rad.
        min_points: fewer valid points in either scan: no match this step (wheels only).
    """

    enabled: bool = True
    fraction: float = 0.05
    candidates: int = 3
    max_range_m: float = 20.0
    resolution_m: float = 0.05
    sigma_m: float = 0.1
    points: int = 60
    window_m: float = 1.5
    pad_m: float = 0.3
    window_rad: float = 0.5
    pad_rad: float = 0.1
    min_points: int = 20

    def __post_init__(self):
        def need(ok, what, why):
            _check(ok, f"scan_odometry.{what}", why)

        need(0 <= self.fraction and self.fraction * self.candidates <= 0.5, "fraction",
             f"must be >= 0 with fraction x candidates <= 0.5, got {self.fraction} x {self.candidates}")
        need(self.candidates >= 1, "candidates", f"must be >= 1, got {self.candidates}")
        sizes = ("max_range_m", "resolution_m", "sigma_m", "window_m", "window_rad", "pad_m", "pad_rad")
        _finite_nonneg(self, sizes, "scan_odometry")
        for name in sizes[:5]:
            need(getattr(self, name) > 0, name, f"must be > 0, got {getattr(self, name)!r}")
        need(self.points >= 10 and self.min_points >= 3, "points / min_points", "must be >= 10 / >= 3")


@dataclass
class MCLParams:
    """Everything the :class:`~hybridloc.mcl.MonteCarloLocalizer` needs.

    Attributes:
        n_particles: M, particle count (fixed unless KLD sampling is on; then the initial count).
        motion, likelihood, resampling, kld, augmented, cluster: the model parameters.
        scan_odometry: the second motion source (:mod:`hybridloc.mcl.scanodom`).
        lost: the lost detector (:mod:`hybridloc.mcl.lost`): scan-fit threshold and hysteresis, and the
            network-disagreement rule the hybrid localizer feeds it.
        init_clearance_m: uniform / Gaussian initialization keeps poses in free cells at least this
            far from obstacles (the Gaussian falls back to any free cell, then to the map bounds).
        anneal_ess_fraction: after a global start (``init_uniform``) each scan's log-likelihood is scaled by
            the largest β <= 1 that keeps the effective sample size at least this fraction of its value before
            the scan, until a scan is taken whole, one cluster holding 90 % of the weight fits the scan or KLD
            sampling has shrunk the set to its minimum (:mod:`hybridloc.mcl.anneal`); 0 = off (the book). 0.5 is
            the resampling rule's ESS fraction.
    """

    n_particles: int = 2000
    motion: MotionParams = field(default_factory=MotionParams)
    likelihood: LikelihoodFieldParams = field(default_factory=LikelihoodFieldParams)
    resampling: ResamplingParams = field(default_factory=ResamplingParams)
    kld: KLDParams = field(default_factory=KLDParams)
    augmented: AugmentedParams = field(default_factory=AugmentedParams)
    cluster: ClusterParams = field(default_factory=ClusterParams)
    lost: LostParams = field(default_factory=LostParams)
    scan_odometry: ScanOdometryParams = field(default_factory=ScanOdometryParams)
    init_clearance_m: float = 0.1
    anneal_ess_fraction: float = 0.5

    def __post_init__(self):
        _check(isinstance(self.n_particles, int) and self.n_particles >= 1, "n_particles",
               f"must be an integer >= 1, got {self.n_particles!r}")
        _check(self.init_clearance_m >= 0, "init_clearance_m", "must be >= 0")
        _check(0 <= self.anneal_ess_fraction < 1, "anneal_ess_fraction", "must be in [0, 1)")
