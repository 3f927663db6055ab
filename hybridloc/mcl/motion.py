"""Odometry motion model (Probabilistic Robotics table 5.6, sample_motion_model_odometry), vectorized.

The relative motion between two odometry poses is decomposed into rot1, trans, rot2; each
particle gets independently perturbed copies with standard deviations

    sigma_rot1  = sqrt(alpha1 * rot1² + alpha2 * trans²)
    sigma_trans = sqrt(alpha3 * trans² + alpha4 * (rot1² + rot2²))
    sigma_rot2  = sqrt(alpha1 * rot2² + alpha2 * trans²)

(the variance form that ROS amcl uses), where a squared term x² stands for |x|·min(|x|, step) with
``noise_step_m`` / ``noise_step_rad`` (:func:`motion_noise_std`): the book's model for short steps,
errors adding up independently over longer ones. The noise is heavy-tailed: a share ``outlier_fraction``
of the particles (drawn anew each step) gets ``outlier_scale`` times the spread, a contaminated
Gaussian for the odometry's gross errors (slip, a log whose odometry reports forward motion while the
robot backs up, as FR079 does for metres), so that a few particles stay where the robot really went.
As in amcl, rot1 is taken as 0 for translations under 1 cm (the heading of a tiny displacement is
noise), and a backward motion uses the smaller of |rot1| and |π - rot1| in the noise terms so that
reversing is not treated as a half turn.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hybridloc.geometry import angle_diff, relative, wrap_angle
from hybridloc.mcl.params import MotionParams

__all__ = ["odometry_delta", "motion_noise_std", "sample_odometry_motion", "apply_motion", "apply_motion_reference"]


def odometry_delta(odom_prev, odom_now) -> tuple[float, float, float]:
    """Decompose the odometry step (3,) -> (3,) into (rot1, trans, rot2) (rad, m, rad)."""
    p = np.asarray(odom_prev, dtype=np.float64)
    q = np.asarray(odom_now, dtype=np.float64)
    dx, dy = q[0] - p[0], q[1] - p[1]
    trans = math.hypot(dx, dy)
    rot1 = 0.0 if trans < 0.01 else float(angle_diff(math.atan2(dy, dx), p[2]))
    rot2 = float(angle_diff(angle_diff(q[2], p[2]), rot1))
    return rot1, trans, rot2


def motion_noise_std(rot1: float, trans: float, rot2: float, params: MotionParams) -> tuple[float, float, float]:
    """Standard deviations (rad, m, rad) of the noise on (rot1, trans, rot2) for one odometry step.

    PR table 5.6 (amcl's variance form) with each squared term x² replaced by |x|·min(|x|, step), the
    step being ``noise_step_m`` for translations and ``noise_step_rad`` for rotations (the book's model
    for steps up to that size, a random walk beyond). A backward motion uses the smaller of |rot| and
    |π - rot| (reversing is not a half turn).
    """
    r1 = min(abs(rot1), abs(float(angle_diff(rot1, math.pi))))
    r2 = min(abs(rot2), abs(float(angle_diff(rot2, math.pi))))
    t = abs(trans)
    tt = t * min(t, params.noise_step_m)
    rr1 = r1 * min(r1, params.noise_step_rad)
    rr2 = r2 * min(r2, params.noise_step_rad)
    a1, a2, a3, a4 = params.alpha1, params.alpha2, params.alpha3, params.alpha4
    return math.sqrt(a1 * rr1 + a2 * tt), math.sqrt(a3 * tt + a4 * (rr1 + rr2)), math.sqrt(a1 * rr2 + a2 * tt)


def sample_odometry_motion(poses: np.ndarray, odom_prev, odom_now, params: MotionParams,
                           rng: np.random.Generator, normals: np.ndarray | None = None) -> np.ndarray:
    """Propagate particle poses (N, 3) by the odometry step ``odom_prev -> odom_now`` (both (3,)).

    Returns new poses (N, 3) (theta wrapped). With all alphas zero the particles move exactly by
    ``relative(odom_prev, odom_now)`` in their own frames. ``normals``: an optional float64 (3, N)
    work buffer the standard normals are drawn into (saves a large allocation per step); the draws
    are the same as without it.
    """
    rot1, trans, rot2 = odometry_delta(odom_prev, odom_now)
    n = poses.shape[0]
    if n == 0:
        return poses.copy()
    s_r1, s_t, s_r2 = motion_noise_std(rot1, trans, rot2, params)
    if s_r1 == 0.0 and s_t == 0.0 and s_r2 == 0.0:
        from hybridloc.geometry import compose

        return compose(poses, relative(odom_prev, odom_now))
    if (normals is not None and normals.shape == (3, n) and normals.dtype == np.float64
            and normals.flags.c_contiguous):
        z = rng.standard_normal(out=normals)
    else:
        z = rng.standard_normal((3, n))
    if params.outlier_fraction > 0:  # the robust part: these particles do not trust the odometry much
        z[:, rng.random(n) < params.outlier_fraction] *= params.outlier_scale
    return _apply_motion(np.ascontiguousarray(poses, dtype=np.float64), z, rot1, trans, rot2, s_r1, s_t, s_r2)


@nb.njit(cache=True)
def _apply_motion(poses, z, rot1, trans, rot2, s_r1, s_t, s_r2):
    """PR table 5.6 lines 5-10 per particle with the standard normals z (3, N); theta wrapped.

    Serial on purpose: about 3 ms for 100k particles here, while a 2-thread OpenMP region measured
    5x slower whenever the two cores are shared with other processes (``hybridloc bench mcl``).
    """
    n = poses.shape[0]
    out = np.empty_like(poses)
    two_pi = 2.0 * math.pi
    for i in range(n):
        h = poses[i, 2] + (rot1 - s_r1 * z[0, i])
        t = trans - s_t * z[1, i]
        out[i, 0] = poses[i, 0] + t * math.cos(h)
        out[i, 1] = poses[i, 1] + t * math.sin(h)
        a = h + (rot2 - s_r2 * z[2, i])
        while a > math.pi:  # |a| stays within a few pi: two loops beat a float modulo
            a -= two_pi
        while a <= -math.pi:
            a += two_pi
        out[i, 2] = a
    return out


def apply_motion_reference(poses, z, rot1, trans, rot2, s_r1, s_t, s_r2) -> np.ndarray:
    """Plain NumPy twin of the numba motion kernel (PR table 5.6 lines 5-10) with standard normals z (3, N)."""
    h = poses[:, 2] + (rot1 - s_r1 * z[0])
    t = trans - s_t * z[1]
    out = np.empty_like(poses)
    out[:, 0] = poses[:, 0] + t * np.cos(h)
    out[:, 1] = poses[:, 1] + t * np.sin(h)
    out[:, 2] = wrap_angle(h + (rot2 - s_r2 * z[2]))
    return out


def apply_motion(poses, z, rot1, trans, rot2, s_r1, s_t, s_r2) -> np.ndarray:
    """The numba motion kernel (public name of the hot loop, held to :func:`apply_motion_reference`)."""
    return _apply_motion(np.ascontiguousarray(poses, dtype=np.float64), np.ascontiguousarray(z), rot1, trans, rot2,
                         s_r1, s_t, s_r2)
