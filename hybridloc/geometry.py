"""SE(2) geometry on poses ``(x, y, theta)`` — the one place that composes, inverts and interpolates poses,
and converts between yaw and quaternions.

Conventions (DESIGN.md section 3): metres and radians, float64, theta wrapped to (-pi, pi].
Every pose function accepts a single pose of shape ``(3,)`` or a stack of shape ``(N, 3)`` and
broadcasts like NumPy (a ``(3,)`` pose against an ``(N, 3)`` stack is fine).

``compose(a, b)`` is a ⊕ b: the pose b, expressed in the frame a, moved into a's parent frame.
Quaternions are ``(x, y, z, w)`` (the ROS ``geometry_msgs/Quaternion`` order).
"""

from __future__ import annotations

import numpy as np

from hybridloc.errors import InputError

__all__ = [
    "wrap_angle",
    "angle_diff",
    "compose",
    "inverse",
    "relative",
    "transform_points",
    "circular_mean",
    "as_poses",
    "pose_lerp",
    "poses_at",
    "yaw_from_quaternion",
    "quaternion_from_yaw",
]

_TWO_PI = 2.0 * np.pi


def wrap_angle(theta):
    """Wrap angles (rad, any shape) to (-pi, pi]. NaN stays NaN."""
    t = np.asarray(theta, dtype=np.float64)
    w = np.mod(t + np.pi, _TWO_PI) - np.pi  # in [-pi, pi)
    w = np.where(w <= -np.pi, w + _TWO_PI, w)  # -pi -> pi
    return w if w.ndim else float(w)


def angle_diff(a, b):
    """Signed smallest difference ``a - b`` (rad), wrapped to (-pi, pi]."""
    return wrap_angle(np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64))


def as_poses(poses, name: str = "poses") -> np.ndarray:
    """Return ``poses`` as a float64 array of shape (3,) or (N, 3); raise InputError otherwise."""
    p = np.asarray(poses, dtype=np.float64)
    if p.shape[-1:] != (3,) or p.ndim > 2:
        raise InputError(f"{name}: expected shape (3,) or (N, 3), got {p.shape}")
    return p


def compose(a, b):
    """SE(2) composition a ⊕ b for poses (3,) or (N, 3); returns the broadcast shape."""
    a = as_poses(a, "a")
    b = as_poses(b, "b")
    c, s = np.cos(a[..., 2]), np.sin(a[..., 2])
    x = a[..., 0] + c * b[..., 0] - s * b[..., 1]
    y = a[..., 1] + s * b[..., 0] + c * b[..., 1]
    t = wrap_angle(a[..., 2] + b[..., 2])
    return np.stack([x, y, np.asarray(t)], axis=-1)


def inverse(a):
    """SE(2) inverse ⊖a, so that compose(a, inverse(a)) is the identity."""
    a = as_poses(a, "a")
    c, s = np.cos(a[..., 2]), np.sin(a[..., 2])
    x = -c * a[..., 0] - s * a[..., 1]
    y = s * a[..., 0] - c * a[..., 1]
    return np.stack([x, y, np.asarray(wrap_angle(-a[..., 2]))], axis=-1)


def relative(a, b):
    """Pose of b in the frame of a: ⊖a ⊕ b (e.g. odometry increment from a to b)."""
    return compose(inverse(a), b)


def transform_points(pose, points):
    """Move points (M, 2) given in the frame ``pose`` (3,) into the parent frame.

    With poses (N, 3) and points (M, 2) the result is (N, M, 2).
    """
    pose = as_poses(pose, "pose")
    pts = np.asarray(points, dtype=np.float64)
    if pts.shape[-1:] != (2,):
        raise InputError(f"points: expected shape (M, 2), got {pts.shape}")
    c, s = np.cos(pose[..., 2]), np.sin(pose[..., 2])
    if pose.ndim == 2:
        c, s = c[:, None], s[:, None]
        px, py = pose[:, 0:1], pose[:, 1:2]
    else:
        px, py = pose[0], pose[1]
    x = px + c * pts[..., 0] - s * pts[..., 1]
    y = py + s * pts[..., 0] + c * pts[..., 1]
    return np.stack([x, y], axis=-1)


def circular_mean(theta, weights=None, axis=None):
    """Weighted circular mean of angles (rad): atan2(Σ w sin θ, Σ w cos θ), wrapped to (-pi, pi].

    With all weights zero, an empty input or a vanishing resultant (e.g. 0 and pi) the result is NaN:
    there is no mean direction.
    """
    t = np.asarray(theta, dtype=np.float64)
    w = np.ones_like(t) if weights is None else np.asarray(weights, dtype=np.float64)
    s = np.sum(w * np.sin(t), axis=axis)
    c = np.sum(w * np.cos(t), axis=axis)
    out = np.arctan2(s, c)
    scale = np.sum(np.abs(w), axis=axis)
    out = np.where(np.hypot(s, c) <= 1e-12 * np.maximum(scale, 1e-300), np.nan, out)
    return wrap_angle(out)


def pose_lerp(a, b, frac):
    """Poses a fraction ``frac`` of the way from ``a`` to ``b``: x, y linear, theta along the shorter arc.

    Args:
        a, b: (N, 3) poses; frac: (N,) fractions (0 gives ``a``, 1 gives ``b`` up to rounding).

    Returns:
        (N, 3) poses, theta wrapped to (-pi, pi].
    """
    a = as_poses(a, "a").reshape(-1, 3)
    b = as_poses(b, "b").reshape(-1, 3)
    f = np.asarray(frac, dtype=np.float64).reshape(-1)
    xy = a[:, :2] + f[:, None] * (b[:, :2] - a[:, :2])
    th = wrap_angle(a[:, 2] + f * angle_diff(b[:, 2], a[:, 2]))
    return np.column_stack([xy, th])


def poses_at(stamps, poses, query) -> np.ndarray:
    """Trajectory poses (K, 3) at stamps ``query`` (K,): linear interpolation (:func:`pose_lerp`).

    Args:
        stamps: (M,) trajectory stamps (s), sorted ascending; poses: (M, 3) the poses at them.
        query: (K,) stamps (s). Queries before the first / after the last stamp get the first / last
            pose; a query equal to a stamp gets that pose exactly.

    Raises:
        InputError if stamps and poses do not match, are empty, or the stamps are not sorted.
    """
    t = np.asarray(stamps, dtype=np.float64).reshape(-1)
    p = as_poses(poses).reshape(-1, 3)
    q = np.asarray(query, dtype=np.float64).reshape(-1)
    if t.shape[0] != p.shape[0] or t.shape[0] == 0:
        raise InputError(f"poses_at: need matching non-empty stamps and poses, got {t.shape[0]} and {p.shape[0]}")
    if np.any(np.diff(t) < 0):
        raise InputError("poses_at: trajectory stamps must be sorted ascending")
    if t.shape[0] == 1:
        return np.repeat(p, q.shape[0], axis=0)
    hi = np.clip(np.searchsorted(t, q, side="right"), 1, t.shape[0] - 1)
    lo = hi - 1
    span = t[hi] - t[lo]
    frac = np.clip(np.where(span > 0, (q - t[lo]) / np.where(span > 0, span, 1.0), 0.0), 0.0, 1.0)
    return pose_lerp(p[lo], p[hi], frac)


def yaw_from_quaternion(x, y, z, w):
    """Yaw (rad, wrapped to (-pi, pi]) of quaternion(s) (x, y, z, w): the rotation about z.

    Each argument is a number or an array (they broadcast). Scale-invariant: a non-unit quaternion
    gives the yaw of its normalized self. Roll and pitch are ignored (the yaw of the z-y-x Euler angles).
    """
    x, y, z, w = (np.asarray(v, dtype=np.float64) for v in (x, y, z, w))
    return wrap_angle(np.arctan2(2.0 * (w * z + x * y), w * w + x * x - y * y - z * z))


def quaternion_from_yaw(yaw) -> np.ndarray:
    """Unit quaternions (..., 4) ``(x, y, z, w) = (0, 0, sin(yaw/2), cos(yaw/2))``: rotations by ``yaw`` about z."""
    h = 0.5 * np.asarray(yaw, dtype=np.float64)
    z = np.zeros_like(h)
    return np.stack([z, z, np.sin(h), np.cos(h)], axis=-1)
