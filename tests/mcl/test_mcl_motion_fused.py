"""The fused motion kernel (move_particles): the particles of its NumPy reference on the kernel's own draws
(hybridloc.mcl.streams), one key drawn from the caller's generator, in place, and without N-sized temporaries."""

import copy
import math
import tracemalloc

import numpy as np
import pytest
from mcl_simhelp import lab_grid

from hybridloc.errors import InputError
from hybridloc.mcl import MCLParams, MonteCarloLocalizer, MotionParams
from hybridloc.mcl.motion import (
    NO_ALTERNATIVES,
    alternative_steps,
    motion_noise_std,
    move_particles,
    move_particles_kernel,
    move_particles_reference,
    odometry_delta,
)
from hybridloc.mcl.streams import ZIGGURAT, draws, new_key

STEPS = [([0, 0, 0], [0.3, 0.1, 0.2]),      # forward with a turn
         ([1, 2, 3], [0.6, 2.2, 2.5]),      # backward (the heading of the motion is behind the robot)
         ([0, 0, 0], [0.0, 0.0, -1.2]),     # turn in place
         ([0, 0, 0], [0.004, 0.0, 0.0])]    # under 1 cm: rot1 = 0


def reference(poses, odom_prev, odom_now, params, rng, lo, hi):
    """The NumPy reference on the draws the kernel makes under the key move_particles takes from ``rng``."""
    rot1, trans, rot2 = odometry_delta(odom_prev, odom_now)
    s = motion_noise_std(rot1, trans, rot2, params)
    z, u = draws(new_key(rng), poses.shape[0])
    return move_particles_reference(poses, z, u, params.outlier_fraction, params.outlier_scale, rot1, trans, rot2,
                                    *s, lo, hi)


def _close(got, ref):
    np.testing.assert_allclose(got[:, :2], ref[:, :2], rtol=0, atol=1e-12)
    dth = np.angle(np.exp(1j * (got[:, 2] - ref[:, 2])))  # equal as angles (±π may land either side)
    assert np.abs(dth).max() < 1e-12 and np.all(got[:, 2] > -math.pi) and np.all(got[:, 2] <= math.pi)


def start_poses(n, seed=0):
    rng = np.random.default_rng(seed)
    p = np.column_stack([rng.uniform(-1, 5, n), rng.uniform(-1, 5, n), rng.uniform(-math.pi, math.pi, n)])
    p[:5, 2] = [math.pi, -math.pi + 1e-12, 3.14, -3.14, 0.0]
    return p


@pytest.mark.parametrize("outlier_fraction", [0.05, 0.0, 0.5])
@pytest.mark.parametrize("step", STEPS)
def test_the_references_particles_on_the_kernels_draws(outlier_fraction, step):
    params = MotionParams(outlier_fraction=outlier_fraction, alpha1=0.5, alpha3=0.5)
    lo, hi = np.array([0.0, 0.0]), np.array([4.0, 4.0])  # clipping active: poses start in [-1, 5]
    p = start_poses(5000)
    want = reference(p, *step, params, np.random.default_rng(7), lo, hi)
    got = p.copy()
    move_particles(got, *step, params, np.random.default_rng(7), lo, hi)
    _close(got, want)
    assert got[:, 0].min() == 0.0 and got[:, 1].max() == 4.0  # some were clipped
    again = p.copy()
    move_particles(again, *step, params, np.random.default_rng(7), lo, hi)
    np.testing.assert_array_equal(again, got)  # same seed, same particles
    other = p.copy()
    move_particles(other, *step, params, np.random.default_rng(8), lo, hi)
    assert not np.array_equal(other, got)


def test_outliers_are_the_particles_whose_uniform_is_below_the_fraction():
    n = 4000
    p = start_poses(n, 1)
    key = np.uint64(12345)
    z, u = draws(key, n)
    for (a, b), frac in zip(STEPS, (0.05, 0.3, 0.0, 0.05)):
        rot1, trans, rot2 = odometry_delta(a, b)
        s = motion_noise_std(rot1, trans, rot2, MotionParams(alpha1=0.4))
        lo, hi = (0.5, -0.5), (3.5, 4.5)
        ref = move_particles_reference(p, z, u, frac, 5.0, rot1, trans, rot2, *s, lo, hi)
        got = p.copy()
        move_particles_kernel(got, key, frac, 5.0, rot1, trans, rot2, *s, lo[0], lo[1], hi[0], hi[1], *ZIGGURAT,
                              NO_ALTERNATIVES, 0.0)
        _close(got, ref)
        if frac > 0:  # the outliers (u < frac), and only they, move differently from the plain Gaussian
            plain = move_particles_reference(p, z, u, 0.0, 5.0, rot1, trans, rot2, *s, lo, hi)
            out = u < frac
            np.testing.assert_array_equal(ref[~out], plain[~out])
            assert np.all(np.any(ref[out] != plain[out], axis=1)) and abs(out.mean() - frac) < 0.03


def test_no_n_sized_temporaries():
    n = 200_000  # 4.8 MB of poses
    p = start_poses(n)
    params = MotionParams()
    from hybridloc.mcl.motion import MOTION_THREADS

    for _ in range(2 * MOTION_THREADS.trials + 1):  # compile / load both builds, and let the thread choice settle
        move_particles(p, [0, 0, 0], [0.2, 0.0, 0.1], params, np.random.default_rng(0))
    tracemalloc.start()
    move_particles(p, [0.2, 0.0, 0.1], [0.4, 0.05, 0.2], params, np.random.default_rng(1))
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 100_000, peak  # not even one N-sized float64 array (1.6 MB): the draws are made in the kernel


def test_localizer_moves_in_place_with_its_generator():
    grid = lab_grid()
    loc = MonteCarloLocalizer(grid, MCLParams(n_particles=3000), np.random.default_rng(5))
    loc.init_gaussian([2.0, 0.0, 0.3], np.diag([0.3, 0.3, 0.2]))
    loc.predict([0.0, 0.0, 0.0])  # the first odometry only sets the reference
    before = loc.poses.copy()
    view = loc.poses
    rng = copy.deepcopy(loc.rng)
    loc.predict([0.5, 0.1, 0.4])
    x0, y0, x1, y1 = grid.bounds
    want = reference(before, [0, 0, 0], [0.5, 0.1, 0.4], loc.params.motion, rng, [x0, y0],
                     [x1 - 1e-6 * grid.resolution, y1 - 1e-6 * grid.resolution])
    _close(loc.poses, want)
    assert np.shares_memory(view, loc.poses) and not np.array_equal(view, before)  # moved in place
    assert loc.rng.bit_generator.state == rng.bit_generator.state  # one key: the generator moved as the reference's


def test_bad_pose_arrays_are_refused():
    params = MotionParams()
    p = start_poses(10)
    for bad in (p[:, :3:1].T.copy().T, p.astype(np.float32), p[::2]):
        with pytest.raises(InputError, match="writable C-contiguous float64"):
            move_particles(bad, [0, 0, 0], [1, 0, 0], params, np.random.default_rng(0))
    ro = p.copy()
    ro.flags.writeable = False
    with pytest.raises(InputError):
        move_particles(ro, [0, 0, 0], [1, 0, 0], params, np.random.default_rng(0))
    empty = np.zeros((0, 3))
    move_particles(empty, [0, 0, 0], [1, 0, 0], params, np.random.default_rng(0))  # nothing to move


@pytest.mark.parametrize("frac", [0.0, 0.05])
def test_alternative_steps_move_their_shares_as_the_reference(frac):
    """Two alternative increments (scan odometry's candidates) for 10 % of the particles each: the kernel's
    particles are the reference's on the same five draws per particle; the shares are the particles whose fifth
    draw v lies in [0, 0.1) and [0.1, 0.2); the rest move by the odometry step, as without alternatives."""
    n = 6000
    p = start_poses(n, 2)
    params = MotionParams(outlier_fraction=frac, alpha1=0.3)
    step = ([0, 0, 0], [0.5, 0.0, 0.1])
    inc = np.array([[-0.5, 0.02, 0.1, 0.9], [0.4, -0.1, 0.3, 0.7]])
    alt = alternative_steps(inc, params)
    assert alt.shape == (2, 6) and alt[0, :3] == pytest.approx(odometry_delta([0, 0, 0], inc[0, :3]))
    lo, hi = np.array([-10.0, -10.0]), np.array([10.0, 10.0])
    got = p.copy()
    move_particles(got, *step, params, np.random.default_rng(5), lo, hi, alternatives=inc, share=0.1)
    key = new_key(np.random.default_rng(5))
    z, (u, v) = draws(key, n, uniforms=2)
    rot1, trans, rot2 = odometry_delta(*step)
    s = motion_noise_std(rot1, trans, rot2, params)
    _close(got, move_particles_reference(p, z, u, frac, params.outlier_scale, rot1, trans, rot2, *s, lo, hi, v, alt,
                                         0.1))
    wheels = p.copy()
    move_particles(wheels, *step, params, np.random.default_rng(5), lo, hi)  # no alternatives: four draws
    rest = v >= 0.2
    _close(got[rest], wheels[rest])  # the first four draws are the same: the rest moves as without alternatives
    assert 0.08 < np.mean(v < 0.1) < 0.12 and 0.08 < np.mean((v >= 0.1) & (v < 0.2)) < 0.12
    back = got[v < 0.1]  # the first alternative moves them 0.5 m back, where the wheels moved 0.5 m forward
    fwd = p[v < 0.1]
    along = (back[:, 0] - fwd[:, 0]) * np.cos(fwd[:, 2]) + (back[:, 1] - fwd[:, 1]) * np.sin(fwd[:, 2])
    assert np.median(along) == pytest.approx(-0.5, abs=0.05)
