"""What every part of the sequence format shares: names, version, the :class:`Frame` record, YAML-safe values.

See :mod:`hybridloc.formats.sequence` for the on-disk layout.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc.errors import InputError
from hybridloc.sensors import Scan

__all__ = ["FORMAT_NAME", "FORMAT_VERSION", "FORMAT_VERSIONS", "HEADER_NAME", "SPLIT_NAME", "SPLITS", "Frame",
           "yaml_safe", "is_sequence_dir"]

FORMAT_NAME = "hybridloc-sequence"
#: Version of a sequence without per-frame beam geometry (what every writer wrote before version 2).
FORMAT_VERSION = 1
#: Versions this reader knows: 2 adds the optional per-frame ``angle_min`` array (a header of a
#: sequence without it still says 1, so older readers read it; one with it says 2, so they refuse it).
FORMAT_VERSIONS = (1, 2)
HEADER_NAME = "sequence.yaml"
SPLIT_NAME = "split.yaml"
SPLITS = ("train", "val", "test")


@dataclass
class Frame:
    """One time step of a sequence.

    Attributes:
        index: frame number in the sequence (0-based).
        t: time stamp (s).
        scan: the LiDAR scan (ranges float32 (B,), geometry from the sequence's LidarSpec; its
            ``angle_min`` is the frame's own where the sequence stores one per frame).
        image: (H, W, 3) uint8 RGB, or None when the sequence has no camera.
        odom: (3,) float64 cumulative odometry pose (x, y, theta) in the odometry frame.
        gt: (3,) float64 ground-truth pose in the map frame, or None when unknown.
    """

    index: int
    t: float
    scan: Scan
    image: np.ndarray | None
    odom: np.ndarray
    gt: np.ndarray | None


def yaml_safe(obj, where: str):
    """Convert ``obj`` to plain YAML-safe Python (numpy scalars/arrays -> numbers/lists, Path -> str).

    ``where`` names the value in the InputError raised for anything else (e.g. ``"SEQ: meta"``).
    """
    if isinstance(obj, dict):
        return {str(k): yaml_safe(v, f"{where}.{k}") for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [yaml_safe(v, where) for v in obj]
    if isinstance(obj, np.ndarray):
        return yaml_safe(obj.tolist(), where)
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, Path):
        return str(obj)
    if obj is None or isinstance(obj, (bool, int, float, str)):
        return obj
    raise InputError(f"{where}: value of type {type(obj).__name__} cannot be stored in a sequence header")


def is_sequence_dir(path) -> bool:
    """True if ``path`` is a directory holding a sequence header (cheap; does not validate)."""
    p = Path(path)
    return p.is_dir() and not p.name.startswith(".") and (p / HEADER_NAME).is_file()
