"""TUM trajectory files (``t x y z qx qy qz qw`` per line), the format ``evo`` reads with ``evo_* tum``.

Planar poses ``(x, y, theta)`` are written with ``z = 0`` and the quaternion of a rotation by
theta about z; reading keeps x, y and the yaw of the quaternion (z and roll/pitch are dropped).
Lines starting with ``#`` and blank lines are skipped, as evo does.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from hybridloc.errors import InputError, LogFormatError
from hybridloc.geometry import as_poses, quaternion_from_yaw, yaw_from_quaternion

__all__ = ["read_tum", "write_tum", "format_tum"]


def format_tum(stamps, poses) -> str:
    """Text of a TUM file for stamps (N,) s and planar poses (N, 3)."""
    t = np.asarray(stamps, dtype=np.float64).reshape(-1)
    p = as_poses(poses).reshape(-1, 3)
    if t.shape[0] != p.shape[0]:
        raise InputError(f"write_tum: {t.shape[0]} stamps but {p.shape[0]} poses")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(p))):
        raise InputError("write_tum: stamps and poses must be finite")
    q = quaternion_from_yaw(p[:, 2])
    lines = [f"{ti:.9f} {x:.9f} {y:.9f} 0 {qq[0]:.9f} {qq[1]:.9f} {qq[2]:.9f} {qq[3]:.9f}\n"
             for ti, (x, y, _), qq in zip(t, p, q)]
    return "# timestamp tx ty tz qx qy qz qw\n" + "".join(lines)


def write_tum(path, stamps, poses) -> Path:
    """Write stamps (N,) s and planar poses (N, 3) to a TUM file atomically."""
    from hybridloc.io_utils import atomic_write_text

    return atomic_write_text(path, format_tum(stamps, poses))


def read_tum(path) -> tuple[np.ndarray, np.ndarray]:
    """Read a TUM file: ``(stamps (N,) s, poses (N, 3))`` with theta = yaw of the quaternion.

    Raises LogFormatError naming ``path:line`` for a line without exactly 8 numbers, a
    non-finite value or a zero quaternion.
    """
    path = Path(path)
    if not path.is_file():
        raise LogFormatError(f"{path}: TUM trajectory not found")
    rows = []
    try:
        text = path.read_text()
    except UnicodeDecodeError:
        raise LogFormatError(f"{path}: not a text TUM file") from None
    for no, line in enumerate(text.splitlines(), start=1):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        toks = s.replace(",", " ").split()
        if len(toks) != 8:
            raise LogFormatError(f"{path}:{no}: expected 8 fields 't x y z qx qy qz qw', got {len(toks)}")
        try:
            v = [float(x) for x in toks]
        except ValueError:
            raise LogFormatError(f"{path}:{no}: a field is not a number: {s!r}") from None
        if not all(math.isfinite(x) for x in v):
            raise LogFormatError(f"{path}:{no}: non-finite value")
        if sum(x * x for x in v[4:]) < 1e-12:
            raise LogFormatError(f"{path}:{no}: zero quaternion")
        rows.append(v)
    if not rows:
        return np.zeros(0), np.zeros((0, 3))
    a = np.asarray(rows)
    yaw = yaw_from_quaternion(a[:, 4], a[:, 5], a[:, 6], a[:, 7])
    return a[:, 0].copy(), np.column_stack([a[:, 1], a[:, 2], yaw])
