"""Likelihood-field kernel: hand-computed 5x5 values, numba == NumPy reference, edge cases."""

import math

import numpy as np
import pytest
from kernel_slack import boundary_beams, kernel_tolerance

from hybridloc.grid import OccupancyGrid
from hybridloc.mcl import LikelihoodField, LikelihoodFieldParams, beam_subset
from hybridloc.mcl.kernels import (
    likelihood_field_numba,
    likelihood_field_numba_serial,
    likelihood_field_numpy,
    log_likelihood_grid,
    pad_field,
)
from hybridloc.sensors import Scan

# 5 x 5 map, 1 m cells, origin (0, 0), one occupied cell (ix=2, iy=2) centred at (2.5, 2.5).
# z_hit 0.9, z_rand 0.1, sigma_hit 1 m, range_max 10 m, no distance cap:
#   d = 0      : log(0.9 * 0.39894228 + 0.01)              = log(0.36904805)
#   d = 1      : log(0.9 * 0.39894228 * exp(-0.5) + 0.01)  = log(0.22777372)
#   d = sqrt 2 : log(0.9 * 0.39894228 * exp(-1) + 0.01)    = log(0.14208628)
#   off map    : log(0.1 / 10)                             = log(0.01)
L0, L1, L2, LOFF = math.log(0.36904805), math.log(0.22777372), math.log(0.14208628), math.log(0.01)
PARAMS = LikelihoodFieldParams(z_hit=0.9, z_rand=0.1, sigma_hit_m=1.0, max_distance_m=1e9, max_beams=0,
                               random_term="range")


def five_by_five():
    d = np.zeros((5, 5), dtype=np.int16)
    d[2, 2] = 100
    return OccupancyGrid(d, 1.0, (0.0, 0.0, 0.0))


def test_grid_values_hand_computed():
    lf = LikelihoodField(five_by_five(), PARAMS, range_max_m=10.0)
    assert lf.llf.dtype == np.float32 and lf.llf.shape == (5, 5)
    assert lf.llf[2, 2] == pytest.approx(L0, abs=1e-6)
    assert lf.llf[2, 3] == pytest.approx(L1, abs=1e-6)
    assert lf.llf[3, 3] == pytest.approx(L2, abs=1e-6)
    assert lf.off_map_log_lik == pytest.approx(LOFF, abs=1e-6)


# endpoints in the robot frame (m): d=0 cell, d=1 cell, d=sqrt2 cell, off the map
ENDPOINTS = np.array([[2.0, 0.0], [3.0, 0.0], [3.0, 1.0], [10.0, 0.0]])


@pytest.mark.parametrize("reference,parallel_min_evals", [(False, 0), (False, 10**9), (True, 0)])
def test_hand_computed_sum_and_theta_pm_pi(reference, parallel_min_evals):
    from dataclasses import replace

    lf = LikelihoodField(five_by_five(), replace(PARAMS, parallel_min_evals=parallel_min_evals), range_max_m=10.0)
    # facing +x from (0.5, 2.5); facing -x from (4.5, 2.5) with theta = +pi and theta = -pi
    # (mirrored: (3, 1) lands on (1.5, 1.5), also at distance sqrt 2)
    poses = np.array([[0.5, 2.5, 0.0], [4.5, 2.5, math.pi], [4.5, 2.5, -math.pi]])
    out = lf.log_likelihood_endpoints(poses, ENDPOINTS, reference=reference)
    expected = L0 + L1 + L2 + LOFF
    np.testing.assert_allclose(out, [expected] * 3, atol=1e-5)


def test_mount_pose_is_honoured():
    lf = LikelihoodField(five_by_five(), PARAMS, range_max_m=10.0)
    # sensor mounted 1 m ahead of the robot origin; one beam straight ahead at 1 m hits (2.5, 2.5)
    scan = Scan(np.array([1.0], dtype=np.float32), 0.0, 0.1, 0.05, 10.0)
    robot = np.array([[0.5, 2.5, 0.0]])
    with_mount, k = lf.log_likelihood(robot, scan, mount_pose=(1.0, 0.0, 0.0))
    without, _ = lf.log_likelihood(robot, scan)
    assert k == 1
    assert with_mount[0] == pytest.approx(L0, abs=1e-6)
    assert without[0] == pytest.approx(L1, abs=1e-6)  # (1.5, 2.5) is one cell from the obstacle
    # a mount yaw of +pi/2 turns the beam to +y: from (1.5, 2.5) + (0, 1) -> (1.5, 3.5), d = sqrt 2
    turned, _ = lf.log_likelihood(robot, scan, mount_pose=(1.0, 0.0, math.pi / 2))
    assert turned[0] == pytest.approx(L2, abs=1e-6)


def test_numba_equals_numpy_on_seeded_random_input():
    rng = np.random.default_rng(7)
    llf = np.log(0.05 / 12 + 0.95 * rng.random((120, 90))).astype(np.float32)
    off = np.float32(math.log(0.05 / 12))
    n, b = 3000, 97
    # poses partly off the map (x in [-2, 7] m on a 4.5 m wide map), any heading
    poses = np.column_stack([rng.uniform(-2, 7, n), rng.uniform(-1, 7, n), rng.uniform(-4, 4, n)])
    bx, by = rng.uniform(-80, 80, b), rng.uniform(-80, 80, b)
    args = (poses, bx, by, pad_field(llf, off), -0.3, 0.2, 20.0, off)
    fast = likelihood_field_numba(*args)
    serial = likelihood_field_numba_serial(*args)
    ref = likelihood_field_numpy(*args)
    assert fast.shape == (n,) and np.all(np.isfinite(fast))
    near = boundary_beams(poses, bx, by, -0.3, 0.2, 20.0)
    tol = kernel_tolerance(np.append(llf, off), b, near)
    assert np.all(np.abs(fast - ref) <= tol)
    assert tol.min() < 4e-3 and np.mean(near > 0) < 0.15  # the tight bound applies to most particles
    assert np.median(np.abs(fast - ref)) < tol.min() / 10
    np.testing.assert_array_equal(serial, fast)  # the same loop per particle: bit for bit (hybridloc.threadchoice)
    assert np.ptp(ref) > 10  # the input spans many different cells


def test_floor_and_bounds_at_the_map_edges():
    """Endpoints just inside and just outside each edge of a 5 x 5 map (1 m cells), in the padded kernel."""
    llf = np.arange(25, dtype=np.float32).reshape(5, 5)  # cell (iy, ix) holds 5 iy + ix
    off = np.float32(-100.0)
    pose = np.array([[0.0, 0.0, 0.0]])
    pts = [(0.0, 0.0, 0.0), (0.999, 0.5, 0.0), (-0.001, 2.5, off), (-0.999, 2.5, off), (-1.5, 2.5, off),
           (4.999, 4.999, 24.0), (5.0, 2.5, off), (2.5, 5.0, off), (2.5, -0.001, off), (3.2, 1.7, 8.0),
           (-1e6, 3.0, off), (1e6, 3.0, off)]
    for x, y, want in pts:
        args = (pose, np.array([x]), np.array([y]), pad_field(llf, off), 0.0, 0.0, 1.0, off)
        for kernel in (likelihood_field_numba, likelihood_field_numba_serial, likelihood_field_numpy):
            assert kernel(*args)[0] == want, (kernel.__name__, x, y)


def test_off_map_particle_gets_floor_per_beam():
    lf = LikelihoodField(five_by_five(), PARAMS, range_max_m=10.0)
    out = lf.log_likelihood_endpoints(np.array([[100.0, -50.0, 0.3]]), ENDPOINTS)
    assert out[0] == pytest.approx(4 * LOFF, abs=1e-5)


def test_all_no_return_scan_uses_no_beam():
    lf = LikelihoodField(five_by_five(), PARAMS, range_max_m=10.0)
    r = np.array([np.nan, np.inf, -np.inf, -1.0, 0.0, 0.01, 10.0, 12.0], dtype=np.float32)
    scan = Scan(r, -1.0, 0.25, 0.05, 10.0)
    out, k = lf.log_likelihood(np.array([[1.0, 1.0, 0.0], [2.0, 4.0, 1.0]]), scan)
    assert k == 0
    np.testing.assert_array_equal(out, [0.0, 0.0])


def test_no_return_beams_are_skipped_and_valid_ones_used():
    lf = LikelihoodField(five_by_five(), PARAMS, range_max_m=10.0)
    # beams at 0 and pi/2: only the first has a return (2 m ahead, on the obstacle)
    scan = Scan(np.array([2.0, np.nan], dtype=np.float32), 0.0, math.pi / 2, 0.05, 10.0)
    out, k = lf.log_likelihood(np.array([[0.5, 2.5, 0.0]]), scan)
    assert k == 1 and out[0] == pytest.approx(L0, abs=1e-6)


def test_beam_subset_even():
    np.testing.assert_array_equal(beam_subset(360, 60), np.arange(0, 360, 6))
    np.testing.assert_array_equal(beam_subset(7, 0), np.arange(7))
    np.testing.assert_array_equal(beam_subset(7, 10), np.arange(7))
    np.testing.assert_array_equal(beam_subset(10, 4), [0, 2, 5, 7])


def test_distance_cap_and_empty_map():
    d = np.array([[0.0, 1.0, 5.0, np.inf]])
    g = log_likelihood_grid(d, 0.9, 0.1, 1.0, 10.0, max_distance_m=2.0)
    cap = math.log(0.9 * 0.39894228 * math.exp(-2.0) + 0.01)
    assert g[0, 2] == pytest.approx(cap, abs=1e-6)
    assert g[0, 3] == pytest.approx(cap, abs=1e-6)  # inf capped too
    g2 = log_likelihood_grid(d, 0.9, 0.1, 1.0, 10.0)
    assert g2[0, 3] == pytest.approx(LOFF, abs=1e-6)  # no obstacle at all: the floor


def test_effective_beams_and_tempering_hand_values():
    from hybridloc.mcl.likelihood import effective_beams

    # five endpoints 0.1 m apart along a wall, then one 3 m away: 1 + 4 * 0.25 + 1 = 3 beams at 0.4 m
    e = np.array([[1.0, 0.0], [1.0, 0.1], [1.0, 0.2], [1.0, 0.3], [1.0, 0.4], [4.0, 0.4]])
    assert effective_beams(e, 0.4) == pytest.approx(3.0)
    assert effective_beams(e, 0.05) == pytest.approx(6.0)  # all farther apart than 5 cm: independent
    assert effective_beams(e[:1], 0.4) == 1.0 and effective_beams(e[:0], 0.4) == 0.0
    grid = OccupancyGrid(np.zeros((20, 20), np.int16), 0.5, (0.0, 0.0, 0.0))
    lf = LikelihoodField(grid, LikelihoodFieldParams(correlation_length_m=0.4, beam_weight=0.5), range_max_m=10.0)
    assert lf.scan_weight(e) == pytest.approx(0.5 * 3.0 / 6.0)
    poses = np.array([[2.0, 2.0, 0.3]])
    np.testing.assert_allclose(lf.log_likelihood_endpoints(poses, e), 0.25 * lf.sum_log_likelihood(poses, e))
    np.testing.assert_allclose(lf.mean_log_likelihood_endpoints(poses, e), lf.sum_log_likelihood(poses, e) / 6)


def test_distance_random_term_is_the_same_for_every_sensor():
    """The default uniform term spans 2 x max_distance: the floor log(z_rand / 4 m) for max_distance 2 m,
    whatever the sensor's range; with random_term 'range' it is the book's log(z_rand / range_max)."""
    from dataclasses import replace

    p = LikelihoodFieldParams(z_hit=0.9, z_rand=0.1, sigma_hit_m=1.0, max_distance_m=2.0)
    for rmax in (12.0, 80.0):
        lf = LikelihoodField(five_by_five(), p, range_max_m=rmax)
        assert lf.off_map_log_lik == pytest.approx(math.log(0.1 / 4.0), rel=1e-6)
        assert float(lf.llf[2, 2]) == pytest.approx(math.log(0.9 * 0.39894228 + 0.1 / 4.0), rel=1e-6)
    book = LikelihoodField(five_by_five(), replace(p, random_term="range"), range_max_m=80.0)
    assert book.off_map_log_lik == pytest.approx(math.log(0.1 / 80.0), rel=1e-6)
