"""Odometry motion model (Probabilistic Robotics table 5.6, sample_motion_model_odometry), vectorized.

The relative motion between two odometry poses is decomposed into rot1, trans, rot2; each
particle gets independently perturbed copies with standard deviations

    sigma_rot1  = sqrt(alpha1 * rot1² + alpha2 * trans²)
    sigma_trans = sqrt(alpha3 * trans² + alpha4 * (rot1² + rot2²))
    sigma_rot2  = sqrt(alpha1 * rot2² + alpha2 * trans²)

(the variance form that ROS amcl uses). As in amcl, rot1 is taken as 0 for translations under
1 cm (the heading of a tiny displacement is noise), and a backward motion uses the smaller of
|rot1| and |π - rot1| in the noise terms so that reversing is not treated as a half turn.
"""

from __future__ import annotations

import math

import numpy as np

from hybridloc.geometry import angle_diff, relative, wrap_angle
from hybridloc.mcl.params import MotionParams

__all__ = ["odometry_delta", "sample_odometry_motion"]


def odometry_delta(odom_prev, odom_now) -> tuple[float, float, float]:
    """Decompose the odometry step (3,) -> (3,) into (rot1, trans, rot2) (rad, m, rad)."""
    p = np.asarray(odom_prev, dtype=np.float64)
    q = np.asarray(odom_now, dtype=np.float64)
    dx, dy = q[0] - p[0], q[1] - p[1]
    trans = math.hypot(dx, dy)
    rot1 = 0.0 if trans < 0.01 else float(angle_diff(math.atan2(dy, dx), p[2]))
    rot2 = float(angle_diff(angle_diff(q[2], p[2]), rot1))
    return rot1, trans, rot2


def sample_odometry_motion(poses: np.ndarray, odom_prev, odom_now, params: MotionParams,
                           rng: np.random.Generator) -> np.ndarray:
    """Propagate particle poses (N, 3) by the odometry step ``odom_prev -> odom_now`` (both (3,)).

    Returns new poses (N, 3) (theta wrapped). With all alphas zero the particles move exactly by
    ``relative(odom_prev, odom_now)`` in their own frames.
    """
    rot1, trans, rot2 = odometry_delta(odom_prev, odom_now)
    n = poses.shape[0]
    if n == 0:
        return poses.copy()
    r1n = min(abs(rot1), abs(float(angle_diff(rot1, math.pi))))
    r2n = min(abs(rot2), abs(float(angle_diff(rot2, math.pi))))
    a1, a2, a3, a4 = params.alpha1, params.alpha2, params.alpha3, params.alpha4
    s_r1 = math.sqrt(a1 * r1n * r1n + a2 * trans * trans)
    s_t = math.sqrt(a3 * trans * trans + a4 * (r1n * r1n + r2n * r2n))
    s_r2 = math.sqrt(a1 * r2n * r2n + a2 * trans * trans)
    if s_r1 == 0.0 and s_t == 0.0 and s_r2 == 0.0:
        from hybridloc.geometry import compose

        return compose(poses, relative(odom_prev, odom_now))
    z = rng.standard_normal((3, n))
    r1 = rot1 - s_r1 * z[0]
    t = trans - s_t * z[1]
    r2 = rot2 - s_r2 * z[2]
    heading = poses[:, 2] + r1
    out = np.empty_like(poses)
    out[:, 0] = poses[:, 0] + t * np.cos(heading)
    out[:, 1] = poses[:, 1] + t * np.sin(heading)
    out[:, 2] = wrap_angle(heading + r2)
    return out
