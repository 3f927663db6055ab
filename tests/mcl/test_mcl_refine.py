"""Scan-to-map refinement of the reported estimate (hybridloc.mcl.refine): a hand-computed wall, the numba
kernel against its NumPy reference, the half-bin guard, and the localizer's particles left untouched."""

import math

import numpy as np
from mcl_simhelp import LIDAR, lab_grid, noisy_odometry, scans, trajectory

from hybridloc.geometry import angle_diff
from hybridloc.grid import OccupancyGrid
from hybridloc.mcl import MCLParams, MonteCarloLocalizer
from hybridloc.mcl.likelihood import LikelihoodField
from hybridloc.mcl.params import ClusterParams
from hybridloc.mcl.refine import refine_estimate, refine_pose, refine_pose_reference
from hybridloc.sensors import Scan

GRID = lab_grid()


def wall_grid():
    """4 m x 4 m at 0.1 m, one wall: the cell row iy = 20, whose centres lie on y = 2.05 m."""
    d = np.zeros((40, 40), dtype=np.int16)
    d[20, :] = 100
    return OccupancyGrid(d, 0.1, (0.0, 0.0, 0.0))


def test_one_wall_is_found_across_it_and_the_pose_along_it_is_left_alone():
    """End points 1 m ahead of the robot on a line across its heading, the robot at (2.0, 1.05, 0) facing +y
    (heading π/2), so the points lie on the wall's centre line y = 2.05. Within a cell of the wall the distance
    field is |y - 2.05| (bilinear between 0 on the wall row and 0.1 m on the next), so from 3 cm short and
    0.01 rad turned the alignment is exact in y and θ; along the wall (x) the field is flat: x does not move."""
    g = wall_grid()
    xs = np.linspace(-1.0, 1.0, 21)
    pts = np.column_stack([np.full_like(xs, 1.0), xs])  # robot frame: 1 m ahead, spread sideways
    truth = np.array([2.0, 1.05, math.pi / 2])
    start = truth + np.array([0.0, -0.03, 0.01])
    out = refine_pose(start, pts, g.distance_field(), g.origin, g.resolution, sigma_m=0.2, max_distance_m=2.0)
    assert abs(out[1] - truth[1]) < 1e-6 and abs(angle_diff(out[2], truth[2])) < 1e-6, out - truth
    assert out[0] == start[0]  # the flat direction: zero gradient, zero step
    ref = refine_pose_reference(start, pts, g, sigma_m=0.2, max_distance_m=2.0)
    np.testing.assert_allclose(out, ref, atol=1e-9)


def test_kernel_equals_reference_and_recovers_a_real_scan_pose():
    """Lab map, a noiseless 360-beam scan (mount pose 10 cm ahead) at a ground-truth pose, 20 starts within
    5 cm and 2 degrees: every refined pose within 1 cm and 0.3 degrees of the truth, numba equal to NumPy."""
    rng = np.random.default_rng(3)
    gt = trajectory()[40]
    r = scans(GRID, gt[None], LIDAR, rng, sigma_m=0.0, dropout=0.0)[0]
    lf = LikelihoodField(GRID, MCLParams().likelihood, LIDAR.range_max_m)
    e = lf.endpoints(Scan.from_spec(r, LIDAR), LIDAR.mount_pose)
    worst_xy, worst_t = 0.0, 0.0
    for _ in range(20):
        start = gt + np.array([*rng.uniform(-0.05, 0.05, 2), rng.uniform(-1, 1) * math.radians(2)])
        out = refine_pose(start, e, GRID.distance_field(), GRID.origin, GRID.resolution, 0.2, 2.0)
        np.testing.assert_allclose(out, refine_pose_reference(start, e, GRID, 0.2, 2.0), atol=1e-9)
        worst_xy = max(worst_xy, float(np.hypot(*(out[:2] - gt[:2]))))
        worst_t = max(worst_t, abs(float(angle_diff(out[2], gt[2]))))
    assert worst_xy < 0.01 and math.degrees(worst_t) < 0.3, (worst_xy, math.degrees(worst_t))


def test_nothing_to_align_to_leaves_the_pose():
    """A map without walls (distance +inf everywhere), and a scan with fewer usable end points than the minimum."""
    empty = OccupancyGrid(np.zeros((10, 10), dtype=np.int16), 0.1, (0.0, 0.0, 0.0))
    p = np.array([0.5, 0.5, 0.3])
    pts = np.array([[0.2, 0.0], [0.0, 0.2], [-0.2, 0.1]] * 5)
    np.testing.assert_array_equal(refine_pose(p, pts, empty.distance_field(), empty.origin, 0.1, 0.2, 2.0), p)
    g = wall_grid()
    few = np.column_stack([np.full(5, 1.0), np.linspace(-0.2, 0.2, 5)])
    start = np.array([2.0, 1.02, math.pi / 2])
    np.testing.assert_array_equal(refine_pose(start, few, g.distance_field(), g.origin, 0.1, 0.2, 2.0), start)


def test_a_refinement_beyond_half_a_cluster_bin_is_not_taken():
    """The wall again, 3 cm short: the alignment moves 3 cm. With cluster bins of 0.5 m it is taken; with bins
    of 4 cm (half: 2 cm) the cluster's mean is reported as it is; with ``refine: false`` too."""
    g = wall_grid()
    lf = LikelihoodField(g, MCLParams().likelihood, 12.0)
    pts = np.column_stack([np.full(21, 1.0), np.linspace(-1.0, 1.0, 21)])
    start = np.array([2.0, 1.02, math.pi / 2])
    taken = refine_estimate(start, (lf, pts), g, MCLParams())
    assert abs(taken[1] - 1.05) < 1e-6
    for cluster in (ClusterParams(bin_xy_m=0.04), ClusterParams(refine=False)):
        np.testing.assert_array_equal(refine_estimate(start, (lf, pts), g, MCLParams(cluster=cluster)), start)
    np.testing.assert_array_equal(refine_estimate(start, None, g, MCLParams()), start)


def test_refinement_sharpens_the_estimate_and_leaves_the_particles_alone():
    """Lab loop, 300 frames, same seed with and without: the particle sets end bit-identical, and with it each
    step's ``cluster_pose`` and ``fit`` are bit for bit the ``pose`` and ``fit`` without it (the refinement only
    moves the reported pose); the mean position error is lower with it (measured: 0.0085 m against 0.0133 m)."""
    rng = np.random.default_rng(11)
    gt = trajectory()
    odom, ranges = noisy_odometry(gt, rng), scans(GRID, gt, LIDAR, rng)
    err, parts, ests = {}, {}, {}
    for refine in (True, False):
        p = MCLParams(n_particles=500, cluster=ClusterParams(refine=refine))
        loc = MonteCarloLocalizer(GRID, p, np.random.default_rng(0), LIDAR)
        loc.init_gaussian(gt[0], np.diag([0.03**2, 0.03**2, 0.02**2]))
        ests[refine] = [loc.update(odom[i], Scan.from_spec(ranges[i], LIDAR, stamp=0.1 * i)) for i in range(300)]
        e = np.array([x.pose for x in ests[refine]])
        err[refine] = float(np.mean(np.hypot(*(e[:, :2] - gt[:300, :2]).T)))
        parts[refine] = loc.poses.copy()
    np.testing.assert_array_equal(parts[True], parts[False])
    for on, off in zip(ests[True], ests[False]):
        np.testing.assert_array_equal(on.cluster_pose, off.pose)
        np.testing.assert_array_equal(off.cluster_pose, off.pose)
        assert on.fit == off.fit and on.status == off.status
    assert sum(not np.array_equal(x.pose, x.cluster_pose) for x in ests[True]) > 250  # refined on most steps
    assert err[True] < 0.8 * err[False], err


def test_a_new_start_is_not_aligned_to_a_scan_taken_before_it():
    """After 20 tracked steps the localizer is re-initialized 0.1 m beside its place: until the next scan update
    the reported pose is the new cloud's mean (the last scan was taken before the start); the update after it
    aligns again."""
    rng = np.random.default_rng(11)
    gt = trajectory()
    odom, ranges = noisy_odometry(gt, rng), scans(GRID, gt, LIDAR, rng)
    loc = MonteCarloLocalizer(GRID, MCLParams(n_particles=300), np.random.default_rng(0), LIDAR)
    loc.init_gaussian(gt[0], np.diag([0.03**2, 0.03**2, 0.02**2]))
    for i in range(20):
        e = loc.update(odom[i], Scan.from_spec(ranges[i], LIDAR, stamp=0.1 * i))
    assert not np.array_equal(e.pose, e.cluster_pose)  # tracking: aligned
    loc.init_gaussian(gt[19] + np.array([0.1, 0.0, 0.0]), np.diag([0.01**2, 0.01**2, 0.005**2]))
    e = loc.estimate()
    np.testing.assert_array_equal(e.pose, e.cluster_pose)
    e = loc.update(odom[20], Scan.from_spec(ranges[20], LIDAR, stamp=2.0))
    assert not np.array_equal(e.pose, e.cluster_pose)
