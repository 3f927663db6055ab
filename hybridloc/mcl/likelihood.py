"""Likelihood-field scan model (PR section 6.4) precomputed once per map.

``LikelihoodField(grid, params)`` turns ``grid.distance_field()`` into a per-cell log-likelihood
``log(z_hit * N(d; 0, sigma_hit) + z_rand / span)`` (float32, or uint16 / uint8 codes of it:
``params.storage``) and evaluates scans for many particle poses with the numba kernels of
:mod:`hybridloc.mcl.kernels`. The span of the uniform term is 2 × max_distance (``random_term: distance``,
the default: a density over endpoint distances, the same for every sensor) or the sensor's range_max
(``random_term: range``, the book's).

Conventions:
  * A beam with no return (NaN, ±inf, <= range_min, >= range_max) is skipped; the beams with a
    return are then subsampled evenly to ``max_beams`` (amcl subsamples first and skips after, so
    a scan with many dropouts can lose most of its beams; here it keeps ``max_beams`` if it has them).
  * An endpoint outside the map gets ``off_map_log_lik = log(z_rand / span)``, the floor.
  * The sensor's mounting pose (robot frame) is composed into the endpoints, so particles are robot
    (base) poses.
"""

from __future__ import annotations

import math

import numpy as np

from hybridloc.errors import InputError
from hybridloc.grid import OccupancyGrid
from hybridloc.mcl.kernels import (
    likelihood_codes_numba,
    likelihood_codes_numba_serial,
    likelihood_codes_numpy,
    likelihood_field_numba,
    likelihood_field_numba_serial,
    likelihood_field_numpy,
    log_likelihood_codes,
    log_likelihood_grid,
    pad_field,
)
from hybridloc.mcl.params import LikelihoodFieldParams
from hybridloc.sensors import Scan
from hybridloc.threadchoice import ThreadChoice

__all__ = ["LikelihoodField", "ScanFit", "beam_subset", "effective_beams", "THREADS"]

#: The measured serial / multi-threaded choice of the scan kernels (``likelihood.parallel_min_evals: null``),
#: one per storage kind: ``THREADS[False]`` the float32 field, ``THREADS[True]`` the coded ones. Below 20,000
#: particle-beam evaluations (e.g. 300 particles x 60 beams, tens of microseconds) the serial kernel runs
#: without a measurement.
THREADS = {False: ThreadChoice("scan likelihood (float32 field)", floor=20_000),
           True: ThreadChoice("scan likelihood (coded field)", floor=20_000)}


def beam_subset(num_beams: int, max_beams: int) -> np.ndarray:
    """Indices (K,) of ``max_beams`` beams spread evenly over ``num_beams`` (all if max_beams is 0)."""
    if max_beams <= 0 or max_beams >= num_beams:
        return np.arange(num_beams)
    return np.unique(np.floor(np.arange(max_beams) * (num_beams / max_beams)).astype(np.int64))


def effective_beams(endpoints_m: np.ndarray, correlation_length_m: float) -> float:
    """N_eff = 1 + Σ_k min(1, ‖e_k − e_{k−1}‖ / length) of endpoints (K, 2) in beam order (K >= 1).

    Neighbouring beams whose endpoints lie within ``correlation_length_m`` of each other see the same
    wall and the same map error: together they count as one independent beam; endpoints farther apart
    count fully. A scan of a corridor wall at 1 m with 1° beams counts about one beam per length.
    """
    e = np.asarray(endpoints_m, dtype=np.float64).reshape(-1, 2)
    if e.shape[0] == 0:
        return 0.0
    gaps = np.hypot(np.diff(e[:, 0]), np.diff(e[:, 1]))
    return 1.0 + float(np.minimum(1.0, gaps / correlation_length_m).sum())


class LikelihoodField:
    """Per-map log-likelihood grid and the scan update.

    Args:
        grid: the occupancy grid (its distance field is computed once and cached by the grid).
        params: z_hit, z_rand, sigma_hit_m, max_distance_m, max_beams, beam_weight.
        range_max_m: the sensor's maximum range (m), the span of the uniform term with ``random_term: range``.

    Attributes:
        llf: (H, W) float32 per-cell log-likelihood, ``llf[iy, ix]`` (``storage: float32``, else None): a view
            of the padded grid the kernels read (:func:`~hybridloc.mcl.kernels.pad_field`).
        codes: (H, W) uint16 / uint8 codes of it (``storage: uint16`` / ``uint8``, else None): the value of
            code q is ``off_map_log_lik + q * code_step`` (:mod:`hybridloc.mcl.kernels`); also a padded view.
        code_step: the value of one code (0 for float32).
        random_span_m: the span of the uniform term (m).
        off_map_log_lik: value of an off-map endpoint, log(z_rand / span).
    """

    def __init__(self, grid: OccupancyGrid, params: LikelihoodFieldParams | None = None,
                 range_max_m: float = 12.0):
        self.grid = grid
        self.params = params or LikelihoodFieldParams()
        if not (math.isfinite(range_max_m) and range_max_m > 0):
            raise InputError(f"range_max_m must be finite and > 0, got {range_max_m}")
        self.range_max_m = float(range_max_m)
        p = self.params
        self.random_span_m = 2.0 * p.max_distance_m if p.random_term == "distance" else self.range_max_m
        self.off_map_log_lik = float(np.float32(math.log(p.z_rand / self.random_span_m)))
        model = (grid.distance_field(), p.z_hit, p.z_rand, p.sigma_hit_m, self.random_span_m, p.max_distance_m)
        self.llf = self.codes = None
        self.code_step = 0.0
        if p.storage == "float32":
            self._padded = pad_field(log_likelihood_grid(*model), np.float32(self.off_map_log_lik))
            self.llf = self._padded[1:, 1:]
            self._kernels = (likelihood_field_numpy, likelihood_field_numba_serial, likelihood_field_numba)
        else:
            dtype = np.dtype(p.storage)
            self.code_step = (self.peak_log_lik - self.off_map_log_lik) / float(np.iinfo(dtype).max)
            self._padded = pad_field(log_likelihood_codes(*model, self.off_map_log_lik, self.code_step, dtype), 0)
            self.codes = self._padded[1:, 1:]
            self._kernels = (likelihood_codes_numpy, likelihood_codes_numba_serial, likelihood_codes_numba)
        self._torch = None
        if p.backend == "torch":
            from hybridloc.mcl.torch_field import TorchScanKernel

            self._torch = TorchScanKernel(self._padded, coded=self.llf is None, device=p.device)
        self._origin = (float(grid.origin[0]), float(grid.origin[1]))
        self._inv_res = 1.0 / grid.resolution

    @property
    def peak_log_lik(self) -> float:
        """Per-beam log-likelihood of an endpoint on an obstacle: log(z_hit N(0; 0, σ) + z_rand / span)."""
        p = self.params
        return math.log(p.z_hit / (p.sigma_hit_m * math.sqrt(2.0 * math.pi)) + p.z_rand / self.random_span_m)

    @property
    def max_error_per_beam(self) -> float:
        """Bound on |stored - exact| per beam's log-likelihood: code_step / 2 for the coded storages, 0 for
        float32 (whose own round-off, about 3e-7 nats, is the reference)."""
        return 0.5 * self.code_step

    @property
    def padded(self) -> np.ndarray:
        """(H + 1, W + 1) the per-cell values (float32 log-likelihoods, or codes) with the off-map pad in row 0 and
        column 0 (:func:`~hybridloc.mcl.kernels.pad_field`): map cell (iy, ix) at [iy + 1, ix + 1]. Read-only use."""
        return self._padded

    @property
    def nbytes(self) -> int:
        """Bytes of the per-cell storage (the grid's cached distance field not included)."""
        return int(self._padded.nbytes)

    def fit_level(self, fraction: float) -> float:
        """The scan fit (mean per-beam log-likelihood) ``fraction`` of the way from the floor (0: beams the
        map does not explain) to the peak (1: every beam on an obstacle)."""
        return self.off_map_log_lik + fraction * (self.peak_log_lik - self.off_map_log_lik)

    # ------------------------------------------------------------------ endpoints
    def endpoints(self, scan: Scan, mount_pose=(0.0, 0.0, 0.0)) -> np.ndarray:
        """Used beam endpoints (K, 2) in the robot frame, metres (no-returns skipped, then subsampled)."""
        idx = np.nonzero(scan.valid)[0]
        idx = idx[beam_subset(idx.shape[0], self.params.max_beams)]
        r = scan.ranges[idx].astype(np.float64)
        a = scan.angle_min + scan.angle_increment * idx.astype(np.float64)
        sx, sy = r * np.cos(a), r * np.sin(a)  # sensor frame
        mx, my, mt = (float(v) for v in mount_pose)
        cm, sm = math.cos(mt), math.sin(mt)
        return np.column_stack([mx + cm * sx - sm * sy, my + sm * sx + cm * sy])

    def _args(self, poses, endpoints_m):
        poses = np.ascontiguousarray(poses, dtype=np.float64).reshape(-1, 3)
        e = np.asarray(endpoints_m, dtype=np.float64).reshape(-1, 2)
        bx = np.ascontiguousarray(e[:, 0] * self._inv_res, dtype=np.float32)
        by = np.ascontiguousarray(e[:, 1] * self._inv_res, dtype=np.float32)
        head = (poses, bx, by, self._padded, self._origin[0], self._origin[1], self._inv_res)
        if self.llf is not None:
            return head + (np.float32(self.off_map_log_lik),)
        return head + (self.off_map_log_lik, self.code_step)

    # ------------------------------------------------------------------ evaluation
    def scan_weight(self, endpoints_m) -> float:
        """The weight of each beam's log-likelihood for this scan: ``beam_weight`` times the tempering
        min(1, N_eff / K) of :func:`effective_beams` (1 without ``correlation_length_m``)."""
        w = self.params.beam_weight
        ell = self.params.correlation_length_m
        e = np.asarray(endpoints_m, dtype=np.float64).reshape(-1, 2)
        if ell > 0 and e.shape[0] > 1:
            w *= min(1.0, effective_beams(e, ell) / e.shape[0])
        return w

    def sum_log_likelihood(self, poses, endpoints_m, reference: bool = False) -> np.ndarray:
        """Σ_k llf(endpoint_k transformed by pose_i) for poses (N, 3), endpoints (K, 2): (N,) float64,
        untempered. ``reference=True`` runs the plain NumPy kernel (same result, for tests and benchmarks).
        Poses must be finite (the localizer guarantees it)."""
        args = self._args(poses, endpoints_m)
        if args[0].shape[0] == 0 or args[1].shape[0] == 0:
            return np.zeros(args[0].shape[0])
        if reference:
            return self._kernels[0](*args)
        if self._torch is not None:
            return self._torch(*args)
        size = args[0].shape[0] * args[1].shape[0]
        fixed = self.params.parallel_min_evals
        if fixed is None:
            return THREADS[self.llf is None].run(size, self._kernels[1], self._kernels[2], *args)
        return (self._kernels[1] if size < fixed else self._kernels[2])(*args)

    def log_likelihood_endpoints(self, poses, endpoints_m, reference: bool = False,
                                 weight: float | None = None) -> np.ndarray:
        """The scan log-likelihood the filter weighs particles by: :meth:`scan_weight` × Σ_k llf(endpoint_k
        transformed by pose_i) for poses (N, 3): (N,) float64. ``weight``: that scan weight when the caller
        has it already (one scan, several evaluations)."""
        out = self.sum_log_likelihood(poses, endpoints_m, reference)
        w = self.scan_weight(endpoints_m) if weight is None else weight
        if w != 1.0:
            out *= w
        return out

    def mean_log_likelihood_endpoints(self, poses, endpoints_m) -> np.ndarray:
        """The scan fit: mean per-beam log-likelihood (no weight or tempering applied) of endpoints (K, 2) at
        poses (N, 3): (N,) float64 (0 where K = 0). This is the scale of :attr:`Estimate.fit`."""
        k = np.asarray(endpoints_m).reshape(-1, 2).shape[0]
        return self.sum_log_likelihood(poses, endpoints_m) / max(k, 1)

    def fit_function(self, scan: Scan, mount_pose=(0.0, 0.0, 0.0)) -> ScanFit:
        """``fits(poses (M, 3)) -> (M,)``: :meth:`mean_log_likelihood_endpoints` of this scan's used beams
        (the endpoints are computed once), a :class:`ScanFit`."""
        return ScanFit(self, self.endpoints(scan, mount_pose))

    def log_likelihood(self, poses, scan: Scan, mount_pose=(0.0, 0.0, 0.0),
                       reference: bool = False) -> tuple[np.ndarray, int]:
        """Scan log-likelihood of robot poses (N, 3): ((N,) float64, number of beams used K).

        With no usable beam the log-likelihood is 0 for every pose and K = 0.
        """
        e = self.endpoints(scan, mount_pose)
        return self.log_likelihood_endpoints(poses, e, reference=reference), int(e.shape[0])


class ScanFit:
    """The scan fit of one scan as a function of pose: ``fits(poses (M, 3)) -> (M,)`` mean per-beam
    log-likelihood (:meth:`LikelihoodField.mean_log_likelihood_endpoints`).

    ``nats``: the filter's log-likelihood ratio between two poses whose fits differ by 1 (the beams used times
    the scan weight, i.e. beam_weight × min(K, N_eff)): a fit difference Δ is Δ · nats of the evidence the
    filter weighs particles by (hotel corridor, 180 beams used: about 48, so 0.02 per beam is one nat).
    Computed on first use (None) or given.
    """

    __slots__ = ("field", "endpoints", "_nats")

    def __init__(self, field: LikelihoodField, endpoints: np.ndarray, nats: float | None = None):
        self.field, self.endpoints = field, endpoints
        self._nats = None if nats is None else float(nats)

    @property
    def nats(self) -> float:
        if self._nats is None:
            self._nats = self.field.scan_weight(self.endpoints) * self.endpoints.shape[0]
        return self._nats

    def __call__(self, poses) -> np.ndarray:
        return self.field.mean_log_likelihood_endpoints(poses, self.endpoints)
