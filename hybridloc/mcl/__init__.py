"""Monte Carlo localization on an occupancy grid (no torch).

    from hybridloc.mcl import MonteCarloLocalizer, MCLParams, Estimate, LikelihoodField

Modules: :mod:`~hybridloc.mcl.kernels` (numba likelihood-field kernel + NumPy reference),
:mod:`~hybridloc.mcl.likelihood` (per-map log-likelihood grid), :mod:`~hybridloc.mcl.motion`
(odometry motion model), :mod:`~hybridloc.mcl.resampling`, :mod:`~hybridloc.mcl.kld`,
:mod:`~hybridloc.mcl.cluster` (heaviest-cluster estimate), :mod:`~hybridloc.mcl.refine` (that estimate aligned
to the map by its scan), :mod:`~hybridloc.mcl.lost` (the one lost
detector), :mod:`~hybridloc.mcl.odometry`, :mod:`~hybridloc.mcl.augmented`, :mod:`~hybridloc.mcl.move`
(resample-move), :mod:`~hybridloc.mcl.estimate` and :mod:`~hybridloc.mcl.localizer` (the filter).
"""

from hybridloc.mcl.cluster import heaviest_cluster, weighted_mean_cov
from hybridloc.mcl.estimate import Estimate
from hybridloc.mcl.kld import kld_bound, kld_prefix_size
from hybridloc.mcl.likelihood import LikelihoodField, beam_subset
from hybridloc.mcl.localizer import MonteCarloLocalizer
from hybridloc.mcl.lost import LostDetector, LostParams, mahalanobis
from hybridloc.mcl.motion import odometry_delta, sample_odometry_motion
from hybridloc.mcl.params import (
    AugmentedParams,
    ClusterParams,
    KLDParams,
    LikelihoodFieldParams,
    MCLParams,
    MotionParams,
    ResamplingParams,
    ScanOdometryParams,
)
from hybridloc.mcl.resampling import (
    effective_sample_size,
    multinomial_resample,
    normalize_log_weights,
    resample,
    residual_resample,
    stratified_resample,
    systematic_resample,
)

__all__ = [
    "MonteCarloLocalizer", "MCLParams", "Estimate", "LikelihoodField",
    "MotionParams", "LikelihoodFieldParams", "ResamplingParams", "KLDParams", "AugmentedParams", "ClusterParams",
    "ScanOdometryParams",
    "LostParams", "LostDetector", "mahalanobis",
    "beam_subset", "heaviest_cluster", "weighted_mean_cov", "kld_bound", "kld_prefix_size",
    "odometry_delta", "sample_odometry_motion",
    "normalize_log_weights", "effective_sample_size", "resample",
    "systematic_resample", "stratified_resample", "residual_resample", "multinomial_resample",
]
