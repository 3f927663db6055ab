"""Scan odometry: the score raster, the correlative matcher against its NumPy twin and known motions, the
shares of particles it moves, and a filter that survives odometry reporting forward while the robot backs up."""

import dataclasses
import math

import numpy as np
import pytest
from mcl_simhelp import LIDAR, lab_grid, scans, trajectory

from hybridloc.errors import ConfigError
from hybridloc.geometry import compose, relative
from hybridloc.mcl import MCLParams, MonteCarloLocalizer, MotionParams, ScanOdometryParams
from hybridloc.mcl.scanodom import (
    ScanOdometry,
    match_candidates,
    match_candidates_reference,
    scan_points,
    score_raster,
)
from hybridloc.sensors import Scan

GRID = lab_grid()


def _room_points(rng, n=300):
    """End points (n, 2) on the walls of an L-shaped room with a pillar: no symmetry to alias on."""
    segs = [((0, 0), (6, 0)), ((6, 0), (6, 3)), ((6, 3), (3, 3)), ((3, 3), (3, 5)), ((3, 5), (0, 5)),
            ((0, 5), (0, 0)), ((4, 1), (4.4, 1)), ((4.4, 1), (4.4, 1.4))]
    pts = []
    for k in range(n):
        (ax, ay), (bx, by) = segs[k % len(segs)]
        t = rng.uniform()
        pts.append((ax + t * (bx - ax), ay + t * (by - ay)))
    return np.asarray(pts) + 0.005 * rng.standard_normal((n, 2)) - np.array([2.0, 2.0])


def _seen_from(points, pose):
    """The world points in the frame of a robot at pose (3,)."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    d = points - pose[:2]
    return np.column_stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]])


def test_score_raster_hand_values():
    raster, lo_x, lo_y = score_raster(np.array([[1.0, 2.0]]), res=0.1, sigma=0.1, margin=0.3)
    assert (lo_x, lo_y) == pytest.approx((0.7, 1.7))
    # the point lies on the corner of cells (3, 3) .. (2, 2); a cell centre is 0.05 m from it in x and y
    assert raster.max() == pytest.approx(math.exp(-(0.05**2 + 0.05**2) / (2 * 0.01)), rel=1e-6)
    assert raster[3, 3] == raster.max()
    assert raster[0, 0] == pytest.approx(math.exp(-(0.25**2 + 0.25**2) / 0.02), rel=1e-6)  # centre (0.75, 1.75)
    two, _, _ = score_raster(np.array([[1.0, 2.0], [1.0, 2.0]]), res=0.1, sigma=0.1, margin=0.3)
    np.testing.assert_array_equal(two, raster)  # overlap takes the maximum, not the sum


def test_matcher_equals_reference_and_finds_a_backward_motion(rng):
    """The wheels say 0.5 m forward, the robot backed up 0.45 m and turned 0.1 rad: the best candidate is the
    true increment (within the fine grid), from the numba and the NumPy scorer alike."""
    world = _room_points(rng)
    a, b = np.array([0.5, 0.3, 0.2]), None
    truth = np.array([-0.45, 0.03, 0.1])
    b = compose(a, truth)
    prev, cur = _seen_from(world, a), _seen_from(world, b)
    wheels = np.array([0.5, 0.0, 0.12])
    p = ScanOdometryParams()
    got = match_candidates(prev, cur, wheels, p)
    np.testing.assert_allclose(got, match_candidates_reference(prev, cur, wheels, p), rtol=1e-9)
    assert got.shape == (3, 4) and (np.diff(got[:, 3]) <= 0).all()  # best first
    assert math.dist(got[0, :2], truth[:2]) < 0.03 and abs(got[0, 2] - truth[2]) < 0.01
    assert got[0, 3] > 0.8
    # the serial and the parallel grid scorer: the same numbers
    from hybridloc.mcl.scanodom import _grid_scores_parallel, _grid_scores_serial

    raster, lo_x, lo_y = score_raster(prev, 0.05, 0.1, 0.3)
    args = (np.ascontiguousarray(cur[::3]), raster, lo_x, lo_y, 0.05, 0.0, 0.0, 0.1, 6, 0.1, 5, 0.025)
    np.testing.assert_array_equal(_grid_scores_serial(*args), _grid_scores_parallel(*args))
    # a window too small for it (0.2 m, and the fine grid around its edge) cannot reach 0.45 m back
    small = dataclasses.replace(p, window_m=0.2)
    assert math.dist(match_candidates(prev, cur, wheels, small)[0, :2], truth[:2]) > 0.1


def test_scan_odometry_step_and_its_refusals(rng):
    world = _room_points(rng, 400)
    spec = dict(angle_min=-math.pi, angle_increment=2 * math.pi / 400, range_max=30.0)

    def scan_at(pose):
        q = _seen_from(world, pose)
        order = np.argsort(np.arctan2(q[:, 1], q[:, 0]))
        r = np.full(400, np.nan, dtype=np.float32)
        idx = np.floor((np.arctan2(q[:, 1], q[:, 0]) + math.pi) / spec["angle_increment"]).astype(int) % 400
        r[idx[order]] = np.hypot(q[order, 0], q[order, 1])
        return Scan(r, spec["angle_min"], spec["angle_increment"], 0.05, spec["range_max"], None)

    so = ScanOdometry(ScanOdometryParams())
    a, b = np.array([0.0, 0.0, 0.0]), np.array([0.3, 0.1, 0.05])
    assert so.step(scan_at(a), np.zeros(3), np.zeros(3)).shape == (0, 4)  # no previous scan yet
    got = so.step(scan_at(b), np.zeros(3), relative(a, b))
    assert math.dist(got[0, :2], relative(a, b)[:2]) < 0.05
    assert so.step(None, np.zeros(3), np.zeros(3)).shape == (0, 4) and so.prev is None  # a step with no scan
    off = ScanOdometry(ScanOdometryParams(enabled=False))
    off.step(scan_at(a), np.zeros(3), np.zeros(3))
    assert off.step(scan_at(b), np.zeros(3), relative(a, b)).shape == (0, 4)
    pts = scan_points(scan_at(a), (0.1, 0.0, 0.0), 3.0)
    assert pts.shape[1] == 2 and (np.hypot(pts[:, 0] - 0.1, pts[:, 1]) <= 3.0 + 1e-9).all()


def test_params_are_checked():
    with pytest.raises(ConfigError, match="scan_odometry.fraction"):
        ScanOdometryParams(fraction=0.3, candidates=3)
    with pytest.raises(ConfigError, match="scan_odometry.sigma_m"):
        ScanOdometryParams(sigma_m=0.0)
    with pytest.raises(ConfigError, match="scan_odometry.candidates"):
        ScanOdometryParams(candidates=0)


def test_filter_survives_odometry_that_reports_forward_while_backing_up():
    """Scans 0.5 m apart; for five steps in a row the wheels report 0.5 m forward while the robot backs up 0.5 m
    (FR079's failure). With scan odometry the filter stays on the track; without it, with the blind heavy tail
    that was the default before, the error reaches metres."""
    path = trajectory([(1.0, 1.6), (9.0, 1.6)], step_m=0.5)
    back = path[-2:-8:-1]  # then 3 m back, facing the same way
    gt = np.vstack([path, back])
    odom = [gt[0].copy()]
    for k in range(1, len(gt)):
        d = relative(gt[k - 1], gt[k])
        if k >= len(path):  # the wheels count the backing up as forward motion
            d = np.array([abs(d[0]), d[1], d[2]])
        odom.append(compose(odom[-1], d))
    rng = np.random.default_rng(3)
    ranges = scans(GRID, gt, LIDAR, rng)
    errs = {}
    for on in (True, False):
        params = MCLParams(n_particles=1000, scan_odometry=ScanOdometryParams(enabled=on),
                           motion=MotionParams(outlier_fraction=0.0 if on else 0.05))
        mcl = MonteCarloLocalizer(GRID, params, np.random.default_rng(0), LIDAR)
        mcl.init_gaussian(gt[0], np.diag([0.05**2, 0.05**2, 0.02**2]))
        e = []
        for k in range(len(gt)):
            est = mcl.update(odom[k], Scan.from_spec(ranges[k], LIDAR, stamp=0.1 * k))
            e.append(math.dist(est.pose[:2], gt[k, :2]))
        errs[on] = np.array(e)
    assert errs[True].max() < 0.3
    assert errs[False][-1] > 1.5
