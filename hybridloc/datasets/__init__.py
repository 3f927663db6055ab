"""Real-log dataset builders (layer 2): ground truth from corrected key frames, the Intel join, dataset folders.

* :mod:`~hybridloc.datasets.groundtruth`: :func:`match_scans`, :func:`clean_odometry`,
  :func:`dense_ground_truth`, :func:`keyframe_holdout_error` (arrays in, arrays out);
* :mod:`~hybridloc.datasets.intel`: :func:`build_intel` (raw bag + corrected CARMEN log ->
  :class:`RealLog`), :func:`import_intel` (-> one sequence);
* :mod:`~hybridloc.datasets.splits`: :func:`write_real_dataset` (-> train / val / test folder);
* ground truth from ``.relations`` (``hybridloc groundtruth``): :mod:`~hybridloc.datasets.relgraph`
  (the pose graph), :mod:`~hybridloc.datasets.graphsolve` (robust solve: SciPy, or GTSAM if
  installed), :mod:`~hybridloc.datasets.noisefit` (the noise model, ML and variance components),
  :mod:`~hybridloc.datasets.holdout` (time offset, fit, k-fold hold-out),
  :mod:`~hybridloc.datasets.fromrelations` (:func:`build_from_relations`, :func:`import_relations`).

File formats themselves (CARMEN, bags, sequences) are in :mod:`hybridloc.formats`.
"""

from hybridloc.datasets.fromrelations import build_from_relations, import_relations
from hybridloc.datasets.groundtruth import (
    DEFAULT_ROT_WEIGHT_M_PER_RAD,
    clean_odometry,
    dense_ground_truth,
    keyframe_holdout_error,
    match_scans,
)
from hybridloc.datasets.intel import RealLog, build_intel, import_intel, intel_frames
from hybridloc.datasets.splits import write_real_dataset

__all__ = [
    "DEFAULT_ROT_WEIGHT_M_PER_RAD",
    "RealLog",
    "build_from_relations",
    "build_intel",
    "clean_odometry",
    "dense_ground_truth",
    "import_intel",
    "import_relations",
    "intel_frames",
    "keyframe_holdout_error",
    "match_scans",
    "write_real_dataset",
]
