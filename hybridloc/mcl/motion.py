"""Odometry motion model (Probabilistic Robotics table 5.6, sample_motion_model_odometry), vectorized.

The relative motion between two odometry poses is decomposed into rot1, trans, rot2; each
particle gets independently perturbed copies with standard deviations

    sigma_rot1  = sqrt(alpha1 * rot1² + alpha2 * trans²)
    sigma_trans = sqrt(alpha3 * trans² + alpha4 * (rot1² + rot2²))
    sigma_rot2  = sqrt(alpha1 * rot2² + alpha2 * trans²)

(the variance form that ROS amcl uses), where a squared term x² stands for |x|·min(|x|, step) with
``noise_step_m`` / ``noise_step_rad`` (:func:`motion_noise_std`): the book's model for short steps,
errors adding up independently over longer ones. The noise can be heavy-tailed: a share ``outlier_fraction``
of the particles (drawn anew each step) gets ``outlier_scale`` times the spread, a contaminated Gaussian.
It is off by default: the odometry's gross errors (slip, a log whose odometry reports forward motion while
the robot backs up, as FR079 does for metres) are met by the second motion source, scan odometry
(:mod:`hybridloc.mcl.scanodom`), and a blind tail's wide heading draws let the cloud jump into look-alike
orientations when scans are far apart.
As in amcl, rot1 is taken as 0 for translations under 1 cm (the heading of a tiny displacement is
noise), and a backward motion uses the smaller of |rot1| and |π - rot1| in the noise terms so that
reversing is not treated as a half turn.

The filter's path is :func:`move_particles`: one numba kernel (one or two threads, chosen by timing both:
:data:`MOTION_THREADS`) draws each particle's three normals and its outlier uniform from the particle's own
counter-based stream (:mod:`hybridloc.mcl.streams`, keyed by one draw from the caller's generator), scales
the outliers, moves, wraps θ and clips to the map, in place: no N-sized temporary and no buffer, and the
same particles on one thread or two. :func:`move_particles_reference` is its NumPy twin on the same draws
(:func:`hybridloc.mcl.streams.draws`).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hybridloc.errors import InputError
from hybridloc.geometry import angle_diff, relative, wrap_angle
from hybridloc.mcl.params import MotionParams
from hybridloc.mcl.streams import ZIGGURAT, new_key, next_normal, next_uniform, stream_start
from hybridloc.threadchoice import ThreadChoice
from hybridloc.vecmath import sincos

#: the motion kernels' fast-math flags: fused multiply-adds only (vecmath.sincos needs no reassociation; the
#: kernels keep IEEE NaN / inf semantics)
_FLAGS = {"contract"}

__all__ = ["odometry_delta", "motion_noise_std", "sample_odometry_motion", "move_particles",
           "move_particles_kernel", "move_particles_kernel_parallel", "MOTION_THREADS", "move_particles_reference",
           "apply_motion_reference"]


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
                           rng: np.random.Generator) -> np.ndarray:
    """Propagate particle poses (N, 3) by the odometry step ``odom_prev -> odom_now`` (both (3,)).

    Returns new poses (N, 3) (theta wrapped): :func:`move_particles` on a copy, without bounds. With all
    alphas zero the particles move exactly by ``relative(odom_prev, odom_now)`` in their own frames.
    """
    out = np.array(poses, dtype=np.float64, order="C", copy=True).reshape(-1, 3)
    move_particles(out, odom_prev, odom_now, params, rng)
    return out


#: no alternative increments (the wheels alone): the kernels' ``alt`` argument
NO_ALTERNATIVES = np.zeros((0, 6))


def alternative_steps(increments, params: MotionParams) -> np.ndarray:
    """(K, 6) rows (rot1, trans, rot2, s_r1, s_t, s_r2) of alternative motion increments (K, ≥3) (x, y, θ of the
    new pose in the old one's frame, m, m, rad), each with the noise the motion model gives that step."""
    inc = np.asarray(increments, dtype=np.float64)
    inc = inc.reshape(-1, inc.shape[-1]) if inc.size else np.zeros((0, 3))
    rows = []
    for x, y, t in inc[:, :3]:
        d = odometry_delta((0.0, 0.0, 0.0), (x, y, t))
        rows.append(d + motion_noise_std(*d, params))
    return np.array(rows, dtype=np.float64).reshape(-1, 6)


def move_particles(poses: np.ndarray, odom_prev, odom_now, params: MotionParams, rng: np.random.Generator,
                   lo=(-np.inf, -np.inf), hi=(np.inf, np.inf), alternatives=None, share: float = 0.0) -> None:
    """Move particle poses (N, 3) in place by the odometry step ``odom_prev -> odom_now`` (both (3,)), then
    clip x, y to ``[lo, hi]`` (2,) each (m): the fused kernel, no N-sized temporary per step.

    ``alternatives`` (K, ≥3): other measures of the same motion (scan odometry's candidates,
    :mod:`hybridloc.mcl.scanodom`), increments in the old pose's frame; a share ``share`` of the particles
    moves by each instead of the odometry step (the motion model is the mixture), each with its own noise.

    ``poses`` must be a writable C-contiguous float64 array. Draws one key from ``rng``
    (:func:`hybridloc.mcl.streams.new_key`) when the step has noise or alternatives; particle i's three standard
    normals, its outlier uniform (an outlier when it is below ``outlier_fraction``) and, with alternatives, a
    second uniform v (alternative j when j·share <= v < (j+1)·share) come from its stream under that key, so the
    same seed gives the same particles whatever the thread count.
    """
    if not (isinstance(poses, np.ndarray) and poses.dtype == np.float64 and poses.ndim == 2
            and poses.shape[1] == 3 and poses.flags.c_contiguous and poses.flags.writeable):
        raise InputError("move_particles: poses must be a writable C-contiguous float64 (N, 3) array")
    n = poses.shape[0]
    if n == 0:
        return
    rot1, trans, rot2 = odometry_delta(odom_prev, odom_now)
    s_r1, s_t, s_r2 = motion_noise_std(rot1, trans, rot2, params)
    lo_x, lo_y = (float(v) for v in lo)
    hi_x, hi_y = (float(v) for v in hi)
    alt = NO_ALTERNATIVES if alternatives is None or share <= 0 else alternative_steps(alternatives, params)
    if s_r1 == 0.0 and s_t == 0.0 and s_r2 == 0.0 and alt.shape[0] == 0:
        from hybridloc.geometry import compose

        poses[:] = compose(poses, relative(odom_prev, odom_now))
        np.clip(poses[:, :2], (lo_x, lo_y), (hi_x, hi_y), out=poses[:, :2])
        return
    MOTION_THREADS.run(n, move_particles_kernel, move_particles_kernel_parallel, poses, new_key(rng),
                       float(params.outlier_fraction), float(params.outlier_scale), rot1, trans, rot2, s_r1, s_t,
                       s_r2, lo_x, lo_y, hi_x, hi_y, *ZIGGURAT, alt, float(share) if alt.shape[0] else 0.0)


@nb.njit(cache=True, boundscheck=False, fastmath=_FLAGS)
def _move_range(poses, lo, hi, key, frac, scale, rot1, trans, rot2, s_r1, s_t, s_r2, lo_x, lo_y, hi_x, hi_y, ki, wi, fi,
                alt, share):
    """PR table 5.6 lines 5-10 for particles lo..hi-1, in place, each on its own draws: the loop of both builds.
    (The body is written in the loop: as a function numba inlines per particle the loop ran 45 % slower.)"""
    for i in range(lo, hi):
        st = stream_start(key, i)
        st, z0 = next_normal(st, ki, wi, fi)
        st, z1 = next_normal(st, ki, wi, fi)
        st, z2 = next_normal(st, ki, wi, fi)
        st, u = next_uniform(st)
        r1, tr, r2, e1, et, e2 = rot1, trans, rot2, s_r1, s_t, s_r2
        if share > 0.0:  # the mixture with the alternatives: a fifth draw picks the source
            st, v = next_uniform(st)
            j = int(v / share)
            if j < alt.shape[0]:
                r1, tr, r2, e1, et, e2 = alt[j, 0], alt[j, 1], alt[j, 2], alt[j, 3], alt[j, 4], alt[j, 5]
        f = scale if frac > 0.0 and u < frac else 1.0
        h = poses[i, 2] + (r1 - e1 * (z0 * f))
        t = tr - et * (z1 * f)
        sn, cs = sincos(h)  # written out (hybridloc.vecmath): a fifth of the C library's time
        x = poses[i, 0] + t * cs
        y = poses[i, 1] + t * sn
        a = h + (r2 - e2 * (z2 * f))
        while a > math.pi:
            a -= 2.0 * math.pi
        while a <= -math.pi:
            a += 2.0 * math.pi
        poses[i, 0] = min(max(x, lo_x), hi_x)
        poses[i, 1] = min(max(y, lo_y), hi_y)
        poses[i, 2] = a


@nb.njit(cache=True, boundscheck=False, fastmath=_FLAGS)
def move_particles_kernel(poses, key, frac, scale, rot1, trans, rot2, s_r1, s_t, s_r2, lo_x, lo_y, hi_x, hi_y,
                          ki, wi, fi, alt, share):
    """PR table 5.6 lines 5-10 per particle, in place, with the draws, the outlier scaling and the bounds fused in.

    Args:
        poses: (N, 3) float64 (m, m, rad), C-contiguous, overwritten with the moved poses (θ wrapped to
            (-π, π], x, y clipped to [lo_x, hi_x] × [lo_y, hi_y], m).
        key: uint64 stream key; particle i draws z0, z1, z2 (standard normals) then u (uniform in [0, 1)) from
            its stream (:func:`hybridloc.mcl.streams.draws` gives them): an outlier (its normals times
            ``scale``) when frac > 0 and u < frac.
        rot1, trans, rot2: the odometry step (rad, m, rad); s_r1, s_t, s_r2: their noise std.
        ki, wi, fi: :data:`hybridloc.mcl.streams.ZIGGURAT`.
        alt, share: (K, 6) alternative steps (:func:`alternative_steps`) and the share of the particles each
            moves (0: none; then no fifth draw): particle i's fifth draw v picks alternative int(v / share).

    This is the serial build; :func:`move_particles_kernel_parallel` runs the same body over two threads, and
    :data:`MOTION_THREADS` picks the faster by timing both (same result).
    """
    _move_range(poses, 0, poses.shape[0], key, frac, scale, rot1, trans, rot2, s_r1, s_t, s_r2, lo_x, lo_y, hi_x, hi_y,
                ki, wi, fi, alt, share)


_CHUNK = 2048  # particles per work item of the parallel build


@nb.njit(cache=True, boundscheck=False, parallel=True, fastmath=_FLAGS)
def move_particles_kernel_parallel(poses, key, frac, scale, rot1, trans, rot2, s_r1, s_t, s_r2, lo_x, lo_y, hi_x,
                                   hi_y, ki, wi, fi, alt, share):
    """Multi-threaded twin of :func:`move_particles_kernel` (each particle by the same code: bit-identical)."""
    n = poses.shape[0]
    for c in nb.prange((n + _CHUNK - 1) // _CHUNK):
        _move_range(poses, c * _CHUNK, min(n, (c + 1) * _CHUNK), key, frac, scale, rot1, trans, rot2, s_r1, s_t, s_r2,
                    lo_x, lo_y, hi_x, hi_y, ki, wi, fi, alt, share)


#: the measured serial / parallel choice of the motion kernel (from 20k particles; below, one thread)
MOTION_THREADS = ThreadChoice("motion model", floor=20_000)


def move_particles_reference(poses, z, u, frac, scale, rot1, trans, rot2, s_r1, s_t, s_r2, lo, hi, v=None,
                             alt=NO_ALTERNATIVES, share: float = 0.0) -> np.ndarray:
    """Plain NumPy twin of the fused kernel: new poses (N, 3) from poses (N, 3), standard normals z (3, N)
    and uniforms u (N,) (outliers: u < frac, their normals times ``scale``), x, y clipped to [lo, hi]; with
    alternatives ``alt`` (K, 6) and ``share`` > 0, particle i moves by alt[int(v_i / share)] when that is < K."""
    z = np.where(np.asarray(u) < frac, scale, 1.0) * z if frac > 0 else z
    p = np.asarray(poses, dtype=np.float64)
    out = apply_motion_reference(p, z, rot1, trans, rot2, s_r1, s_t, s_r2)
    if share > 0 and len(alt):
        j = (np.asarray(v) / share).astype(np.int64)
        for k in range(len(alt)):
            m = j == k
            out[m] = apply_motion_reference(p[m], z[:, m], *alt[k])
    out[:, :2] = np.clip(out[:, :2], lo, hi)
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
