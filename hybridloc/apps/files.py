"""File writers shared by the jobs: JSON (NumPy-aware) and figures, each written atomically."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

__all__ = ["write_json", "save_png", "to_strict_json"]


def _default(o):
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(type(o).__name__)


def write_json(path, obj) -> None:
    """``obj`` as indented JSON (NumPy scalars and arrays converted; NaN written as ``NaN``)."""
    from hybridloc.io_utils import atomic_write_text

    atomic_write_text(Path(path), json.dumps(obj, indent=2, default=_default, allow_nan=True))


def to_strict_json(obj):
    """Dict keys → str, NumPy scalars → Python, non-finite floats → None (strict JSON)."""
    if isinstance(obj, dict):
        return {str(k): to_strict_json(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_strict_json(v) for v in obj]
    if isinstance(obj, (np.floating, float)):
        f = float(obj)
        return f if np.isfinite(f) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.bool_):
        return bool(obj)
    return obj


def save_png(fig, path, dpi: int = 110) -> Path:
    """Save a matplotlib figure to ``path`` (PNG, tight bounding box, atomic) and return the path."""
    from hybridloc.io_utils import atomic_path

    path = Path(path)
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=dpi, bbox_inches="tight", format="png")
    return path
