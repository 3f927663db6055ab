"""TUM trajectory files (``t x y z qx qy qz qw`` per line), the format ``evo`` reads with ``evo_* tum``.

Planar poses ``(x, y, theta)`` are written with ``z = 0`` and the quaternion of a rotation by
theta about z; reading keeps x, y and the yaw of the quaternion (z and roll/pitch are dropped).
Lines starting with ``#`` and blank lines are skipped, as evo does.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hybridloc.errors import InputError
from hybridloc.formats.textrows import numeric_rows, read_text_file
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
    path, text = read_text_file(path, "TUM trajectory")
    a = numeric_rows(path, text, "t x y z qx qy qz qw", commas=True,
                     check=lambda v: "zero quaternion" if sum(x * x for x in v[4:]) < 1e-12 else None)
    if not len(a):
        return np.zeros(0), np.zeros((0, 3))
    yaw = yaw_from_quaternion(a[:, 4], a[:, 5], a[:, 6], a[:, 7])
    return a[:, 0].copy(), np.column_stack([a[:, 1], a[:, 2], yaw])
