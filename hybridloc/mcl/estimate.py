"""What a localizer believes after a step: the :class:`Estimate` (DESIGN.md section 3).

Conditions that do not raise but are reported in ``Estimate.flags`` (the flags of the latest call):

* ``odom_invalid``: odometry with NaN/inf or |x|, |y| > 1e9 m -> ignored (no motion applied).
* ``odom_jump``: one odometry step translating more than ``max_step_d_m`` -> that step (and the
  motion since the last filter step, which is below the update thresholds) is not applied; later steps
  are relative to the new odometry. Every turn is applied.
* ``time_backwards``: a scan stamped earlier than the previous one -> the whole update is skipped.
* ``invalid_stamp``: a NaN / inf stamp -> the scan is used but its stamp is ignored.
* ``no_valid_beams``: no beam of the scan has a return -> the scan update is skipped.
* ``all_weights_-inf``: every log-weight became -inf (or NaN) -> weights reset to uniform over
  the current particles.
* ``nan_log_lik``: ``reweight`` received NaN values -> counted as -inf.
* ``injected``: augmented MCL replaced some particles with uniform free-space poses.
* ``resampled``: the set was resampled; ``moved``: resample-move ran.
* ``uninitialized``: an update before any initialization (only the odometry is tracked).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

__all__ = ["Estimate", "UNINITIALIZED_COV"]

#: Covariance reported before any initialization: nothing is known (m², m², rad²; θ uniform).
UNINITIALIZED_COV = np.diag([1e6, 1e6, math.pi**2 / 3.0])


@dataclass
class Estimate:
    """What the localizer believes after a step.

    Attributes:
        pose: (3,) robot pose (m, m, rad): the mean of the heaviest cluster aligned to the map by the scan
            (:mod:`hybridloc.mcl.refine`, ``cluster.refine``; zeros if uninitialized).
        cov: (3, 3) covariance of that cluster (m², m·rad, rad²), symmetric PSD; a huge diagonal if
            uninitialized.
        status: 'uninitialized' | 'tracking' | 'lost' (the lost detector's scan fit verdict, see
            :mod:`hybridloc.mcl.lost`) | 'recovering' (augmented MCL injecting with probability above
            ``augmented.recovering_p``, or the heaviest cluster holds < 50 % of the weight).
        n_particles: current particle count; ess: effective sample size 1 / Σ w² (before resampling).
        fit: mean per-beam log-likelihood of the scan at ``cluster_pose`` (NaN-free; -inf never; the
            off-map floor log(z_rand / range_max) at worst; 0.0 before the first scan).
        reason: why the particles were last (re-)initialized ('init_gaussian', 'init_uniform',
            'inject', 'all_weights_-inf') or None.
        flags: conditions seen during the latest call (see the module docstring).
        timings_ms: time per stage of the latest filter step (motion, scan, resample, estimate).
        stamp: the latest valid scan stamp (s) or None.
        cluster_weight: fraction of the total weight in the heaviest cluster (0..1).
        cluster_pose: (3,) the heaviest cluster's mean before that alignment (``pose`` if not given): what the
            lost detector and the hybrid's decisions read, so the alignment changes only the reported pose.
    """

    pose: np.ndarray
    cov: np.ndarray
    status: str
    n_particles: int
    ess: float
    fit: float
    reason: str | None = None
    flags: tuple[str, ...] = ()
    timings_ms: dict[str, float] = field(default_factory=dict)
    stamp: float | None = None
    cluster_weight: float = 0.0
    cluster_pose: np.ndarray | None = None

    def __post_init__(self):
        if self.cluster_pose is None:
            self.cluster_pose = np.array(self.pose, dtype=np.float64)  # a copy: the two never alias
