"""Real-log dataset builders (layer 2): ground truth from corrected key frames, the Intel join, dataset folders.

* :mod:`~hybridloc.datasets.groundtruth`: :func:`match_scans`, :func:`clean_odometry`,
  :func:`dense_ground_truth`, :func:`keyframe_holdout_error` (arrays in, arrays out);
* :mod:`~hybridloc.datasets.intel`: :func:`build_intel` (raw bag + corrected CARMEN log ->
  :class:`RealLog`), :func:`import_intel` (-> one sequence);
* :mod:`~hybridloc.datasets.splits`: :func:`write_real_dataset` (-> train / val / test folder).

File formats themselves (CARMEN, bags, sequences) are in :mod:`hybridloc.formats`.
"""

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
    "build_intel",
    "clean_odometry",
    "dense_ground_truth",
    "import_intel",
    "intel_frames",
    "keyframe_holdout_error",
    "match_scans",
    "write_real_dataset",
]
