"""Log-odds mapping: hand-computed single beams, and a map rebuilt from scans ray cast in a known map."""

import math

import numpy as np
import pytest

from hybridloc.errors import ConfigError, InputError
from hybridloc.mapping import (
    MapBuildParams,
    build_map,
    integrate_rays,
    integrate_rays_reference,
    integrate_scans,
    logodds_to_grid,
)
from hybridloc.sensors import LidarSpec


def _one_beam_lidar(angle=0.0, rmax=10.0):
    return LidarSpec(num_beams=1, angle_min_rad=angle, angle_increment_rad=0.1, range_min_m=0.05, range_max_m=rmax)


def test_single_beam_hand_computed():
    # 0.25 m cells, origin (0, 0); a beam from (0.1, 0.1) along +x with range 1.0 ends in cell (4, 0):
    # cells (0..3, 0) are traversed (free, -l_free each), cell (4, 0) gets +l_occ, nothing else changes.
    p = MapBuildParams(resolution_m=0.25, l_occ=0.9, l_free=0.3, obstacle_thickness_m=0.0)
    lo = np.zeros((3, 8), np.float32)
    hits = np.zeros((3, 8), np.int32)
    integrate_scans(lo, hits, (0.0, 0.0), 0.25, np.array([[0.1, 0.1, 0.0]]), np.array([[1.0]]),
                    _one_beam_lidar(), p)
    expect = np.zeros((3, 8), np.float32)
    expect[0, :4] = -0.3
    expect[0, 4] = 0.9
    np.testing.assert_allclose(lo, expect)
    assert hits[0, 4] == 1 and hits.sum() == 1
    # the same beam twice more: log-odds add up and clamp at l_max / l_min
    p2 = MapBuildParams(resolution_m=0.25, l_occ=0.9, l_free=0.3, l_min=-0.5, l_max=2.0, obstacle_thickness_m=0.0)
    for _ in range(3):
        integrate_scans(lo, hits, (0.0, 0.0), 0.25, np.array([[0.1, 0.1, 0.0]]), np.array([[1.0]]),
                        _one_beam_lidar(), p2)
    assert lo[0, 4] == pytest.approx(2.0) and lo[0, 0] == pytest.approx(-0.5)


def test_obstacle_thickness_keeps_the_cells_before_the_end_point():
    # the beam of test_single_beam_hand_computed enters cells (0..3, 0) at 0, 0.15, 0.40 and 0.65 m and ends
    # at 1.0 m in cell (4, 0). alpha = 0.5: cleared up to 1.0 - 0.25 = 0.75 m, all four cells; alpha = 0.8:
    # up to 0.6 m, cells 0-2 only (cell 3 is entered at 0.65 m); the end cell is occupied either way
    for alpha, n_free in ((0.5, 4), (0.8, 3), (4.0, 1)):  # beyond the range: only the sensor's own cell
        p = MapBuildParams(resolution_m=0.25, l_occ=0.9, l_free=0.3, obstacle_thickness_m=alpha)
        lo, hits = np.zeros((3, 8), np.float32), np.zeros((3, 8), np.int32)
        integrate_scans(lo, hits, (0.0, 0.0), 0.25, np.array([[0.1, 0.1, 0.0]]), np.array([[1.0]]),
                        _one_beam_lidar(), p)
        expect = np.zeros((3, 8), np.float32)
        expect[0, :n_free] = -0.3
        expect[0, 4] = 0.9
        np.testing.assert_allclose(lo, expect)
    # a return beyond the usable range is a free-space ray of that length: no margin, no end point
    p = MapBuildParams(resolution_m=0.25, max_usable_range_m=1.0, obstacle_thickness_m=0.8)
    lo, hits = np.zeros((3, 8), np.float32), np.zeros((3, 8), np.int32)
    integrate_scans(lo, hits, (0.0, 0.0), 0.25, np.array([[0.1, 0.1, 0.0]]), np.array([[3.0]]), _one_beam_lidar(), p)
    assert (lo[0, :4] < 0).all() and hits.sum() == 0 and lo[0, 4] == 0
    with pytest.raises(ConfigError, match="obstacle_thickness_m"):
        MapBuildParams(obstacle_thickness_m=-0.1)


def test_diagonal_beam_and_mount_pose():
    # sensor mounted 0.5 m ahead, facing +45 deg; robot at (0.05, 0.05) heading 0 -> beam from (0.55, 0.05)
    lidar = LidarSpec(num_beams=1, angle_min_rad=0.0, angle_increment_rad=0.1, range_min_m=0.05,
                      range_max_m=10.0, mount_pose=(0.5, 0.0, math.pi / 4))
    p = MapBuildParams(resolution_m=0.1, obstacle_thickness_m=0.0)
    lo = np.zeros((10, 10), np.float32)
    hits = np.zeros((10, 10), np.int32)
    r = 0.4 * math.sqrt(2)  # ends at (0.95, 0.45): cell (9, 4)
    integrate_scans(lo, hits, (0.0, 0.0), 0.1, np.array([[0.05, 0.05, 0.0]]), np.array([[r]]), lidar, p)
    assert hits[4, 9] == 1 and lo[4, 9] == pytest.approx(p.l_occ)
    free = np.argwhere(lo < 0)
    # the walk starts in the sensor's cell (5, 0) and every step moves by one cell in x or y
    assert [5, 0] in free[:, ::-1].tolist()
    assert lo[0, 5] == pytest.approx(-p.l_free)
    assert len(free) == (9 - 5) + (4 - 0)  # cells from (5,0) to (9,4) minus the end cell, 4-connected walk


def test_no_return_and_long_beams():
    p = MapBuildParams(resolution_m=0.5, max_usable_range_m=2.0, no_return_clear_m=1.0)
    lo = np.zeros((1, 12), np.float32)
    hits = np.zeros((1, 12), np.int32)
    poses = np.array([[0.25, 0.25, 0.0]] * 2)
    ranges = np.array([[np.nan], [4.0]])  # no return: clears 1 m; 4 m > usable 2 m: clears 2 m, no hit
    integrate_scans(lo, hits, (0.0, 0.0), 0.5, poses, ranges, _one_beam_lidar(), p)
    assert hits.sum() == 0
    np.testing.assert_allclose(lo[0, :5], [-0.8, -0.8, -0.4, -0.4, 0.0])


def test_thresholding():
    p = MapBuildParams(resolution_m=1.0, min_hits=2)
    lo = np.array([[0.0, -2.0, -1.0, 2.0, 2.0, 0.1]], np.float32)
    hits = np.array([[0, 0, 0, 1, 2, 0]], np.int32)
    g = logodds_to_grid(lo, hits, (0.0, 0.0), p)
    # never seen -> unknown; l = -2: p = 1/(1+e^2) = 0.119 < 0.196 -> free; l = -1: p = 0.269 -> unknown;
    # l = 2 (p = 0.881) but one hit < min_hits -> unknown; l = 2 with 2 hits -> occupied; p = 0.525 -> unknown
    assert g.data.tolist() == [[-1, 0, -1, -1, 100, -1]]


def test_rebuilds_a_known_map(lab_map_path, rng):
    """Scans ray cast in a known map from free poses rebuild its walls: every occupied cell of the
    rebuilt map lies on or next to a wall of the original, and most observed walls come back."""
    from hybridloc.grid import load_map

    truth = load_map(lab_map_path)
    lidar = LidarSpec(num_beams=360, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 360,
                      range_min_m=0.05, range_max_m=12.0)
    poses = truth.sample_free_poses(150, rng, clearance_m=0.3)
    ranges = truth.raycast_poses(poses, lidar.angles, lidar.range_max_m)
    g = build_map(poses, ranges, lidar, MapBuildParams(resolution_m=truth.resolution))
    occ_xy = g.cell_to_world(np.argwhere(g.occupied_mask)[:, ::-1])
    d = truth.distance_at(occ_xy)
    assert occ_xy.shape[0] > 100
    assert np.quantile(d, 0.99) <= 1.5 * truth.resolution
    # free cells of the rebuilt map are free (or unknown) in the truth, essentially never occupied
    free_xy = g.cell_to_world(np.argwhere(g.free_mask)[:, ::-1])
    assert np.mean(truth.distance_at(free_xy) < 0.5 * truth.resolution) < 0.01


def test_bad_input():
    with pytest.raises(ConfigError, match="resolution_m"):
        MapBuildParams(resolution_m=0.0)
    with pytest.raises(InputError, match="no scans"):
        build_map(np.zeros((0, 3)), np.zeros((0, 1)), _one_beam_lidar())
    with pytest.raises(InputError, match="finite"):
        build_map(np.array([[np.nan, 0, 0]]), np.ones((1, 1)), _one_beam_lidar())
    with pytest.raises(InputError, match=r"ranges must be \(1, 1\)"):
        build_map(np.zeros((1, 3)), np.ones((1, 2)), _one_beam_lidar())


def test_integrate_kernel_equals_reference(rng):
    """Seeded random rays in cell units (starts on and off a 30 x 20 grid, axis-aligned, +-pi, zero length)."""
    n = 1500
    ox, oy = rng.uniform(-10, 40, n), rng.uniform(-10, 30, n)
    ox[:100], oy[:100] = np.round(ox[:100]), np.round(oy[:100])  # cell corners
    ang = rng.uniform(-np.pi, np.pi, n)
    ang[100:300] = rng.choice([0.0, np.pi / 2, np.pi, -np.pi, -np.pi / 2, np.pi / 4], 200)
    length = rng.uniform(0, 50, n)
    length[300:350] = 0.0
    hit = rng.random(n) < 0.7
    args = (2.0, 0.05, -1.0, 3.0)  # l_occ, l_free, l_min, l_max: both clamps are reached
    lo, hits = np.zeros((20, 30), np.float32), np.zeros((20, 30), np.int32)
    lo_ref, hits_ref = lo.copy(), hits.copy()
    integrate_rays(ox, oy, ang, length, hit, lo, hits, *args)
    integrate_rays_reference(ox, oy, ang, length, hit, lo_ref, hits_ref, *args)
    assert lo.tobytes() == lo_ref.tobytes() and np.array_equal(hits, hits_ref)
    assert (lo == -1.0).any() and (lo == 3.0).any() and hits.sum() > 100
    # with a clearing margin (alpha / 2 = 2.5 cells): the same in both, and fewer cells cleared
    lo_m, hits_m = np.zeros((20, 30), np.float32), np.zeros((20, 30), np.int32)
    lo_mr, hits_mr = lo_m.copy(), hits_m.copy()
    integrate_rays(ox, oy, ang, length, hit, lo_m, hits_m, *args, 2.5)
    integrate_rays_reference(ox, oy, ang, length, hit, lo_mr, hits_mr, *args, 2.5)
    assert lo_m.tobytes() == lo_mr.tobytes() and np.array_equal(hits_m, hits_mr)
    assert np.array_equal(hits_m, hits) and lo_m.sum() > lo.sum()
