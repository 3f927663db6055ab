"""Scans rendered from a map with a randomized sensor (hybridloc.net.mapscans), and the LiDAR spec loader."""

import math

import numpy as np
import pytest

from hybridloc.errors import ConfigError, MapError
from hybridloc.geometry import compose
from hybridloc.grid import OccupancyGrid
from hybridloc.net.mapscans import SensorRandomization, map_scan_batch, render_map_scans
from hybridloc.sensors import LidarSpec

LIDAR = LidarSpec(num_beams=60, angle_min_rad=-math.pi / 2, angle_increment_rad=math.pi / 59, range_min_m=0.1,
                  range_max_m=8.0, mount_pose=(0.2, 0.0, 0.0))
NONE = SensorRandomization(range_noise_m=(0.0, 0.0), dropout_max=0.0, max_people=0, clutter_max=0,
                           mount_xy_std_m=0.0, mount_yaw_std_rad=0.0)


def room(w=6.0, h=4.0, res=0.05):
    """A w x h m room (one-cell walls) with a pillar; the origin at the corner."""
    nx, ny = int(round(w / res)), int(round(h / res))
    data = np.zeros((ny, nx), dtype=np.int16)
    data[0, :] = data[-1, :] = 100
    data[:, 0] = data[:, -1] = 100
    data[30:40, 50:60] = 100
    return OccupancyGrid(data, res, (0.0, 0.0, 0.0))


GRID = room()


def test_without_randomization_the_scans_are_the_maps():
    poses, r = render_map_scans(GRID, 50, LIDAR, np.random.default_rng(0), NONE)
    assert poses.shape == (50, 3) and r.shape == (50, 60) and r.dtype == np.float32
    want = GRID.raycast_poses(compose(poses, np.array(LIDAR.mount_pose)), LIDAR.angles, LIDAR.range_max_m)
    want[(want >= LIDAR.range_max_m) | (want <= LIDAR.range_min_m)] = np.inf  # no-returns, as the Scan contract
    np.testing.assert_allclose(r, want.astype(np.float32), rtol=0, atol=1e-5)
    assert np.isfinite(r).mean() > 0.9  # a closed room: an 8 m laser's beams return, unless a wall is < 0.1 m away
    assert GRID.is_free(poses[:, :2]).all() and (GRID.distance_at(poses[:, :2]) >= NONE.clearance_m - 1e-9).all()


def test_same_seed_same_scans_and_other_seed_other_scans():
    a = render_map_scans(GRID, 40, LIDAR, np.random.default_rng(5))
    b = render_map_scans(GRID, 40, LIDAR, np.random.default_rng(5))
    c = render_map_scans(GRID, 40, LIDAR, np.random.default_rng(6))
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    assert not np.array_equal(a[0], c[0])


def test_mount_offsets_move_the_label_not_the_sensor():
    """The scans are map_scan_batch's (same draws first; a clearance beyond the 0.2 m mount arm, so no sample is
    drawn again); the label p satisfies p ⊕ (mount ⊕ δ) = sensor pose."""
    rnd = SensorRandomization(range_noise_m=(0.0, 0.0), dropout_max=0.0, max_people=0, clutter_max=0,
                              mount_xy_std_m=0.05, mount_yaw_std_rad=math.radians(2.0), clearance_m=0.3)
    poses, r = render_map_scans(GRID, 200, LIDAR, np.random.default_rng(1), rnd)
    rng = np.random.default_rng(1)
    p0, r0 = map_scan_batch(GRID, 200, LIDAR, rng, rnd.clearance_m, 0, rnd.person_radius_m)
    delta = rng.standard_normal((200, 3)) * [0.05, 0.05, math.radians(2.0)]
    np.testing.assert_array_equal(r, r0)
    sensor = compose(p0, np.array(LIDAR.mount_pose))
    np.testing.assert_allclose(compose(poses, compose(np.array(LIDAR.mount_pose), delta)), sensor, atol=1e-12)
    off = np.hypot(*(poses[:, :2] - p0[:, :2]).T)
    assert 0.03 < np.median(off) < 0.1  # offsets of 5 cm (xy) and 2 deg at a 0.2 m mount arm


def test_range_noise_dropouts_and_clutter_have_their_sizes():
    base = render_map_scans(GRID, 400, LIDAR, np.random.default_rng(2), NONE)[1]
    noisy = render_map_scans(GRID, 400, LIDAR, np.random.default_rng(2),
                             SensorRandomization(range_noise_m=(0.02, 0.02), dropout_max=0.0, max_people=0,
                                                 clutter_max=0, mount_xy_std_m=0.0, mount_yaw_std_rad=0.0))[1]
    both = np.isfinite(noisy) & np.isfinite(base)
    res = noisy[both] - base[both]
    assert abs(res.std() - 0.02) < 0.002 and abs(res.mean()) < 0.002
    drop = render_map_scans(GRID, 400, LIDAR, np.random.default_rng(2),
                            SensorRandomization(range_noise_m=(0.0, 0.0), dropout_max=0.5, max_people=0,
                                                clutter_max=0, mount_xy_std_m=0.0, mount_yaw_std_rad=0.0))[1]
    share = (~np.isfinite(drop)).mean()
    assert 0.22 < share < 0.28, share  # a share uniform in [0, 0.5] per scan: 0.25 on average
    clut = render_map_scans(GRID, 400, LIDAR, np.random.default_rng(2),
                            SensorRandomization(range_noise_m=(0.0, 0.0), dropout_max=0.0, max_people=0,
                                                clutter_max=4, mount_xy_std_m=0.0, mount_yaw_std_rad=0.0))[1]
    short = clut < base - 1e-4
    fin = np.isfinite(clut)
    assert (clut[fin] <= base[fin] + 1e-6).all()  # clutter only shortens beams (below range_min: a no-return)
    per_scan = short.sum(1)
    assert 2.0 < per_scan.mean() < 6.0 and per_scan.max() <= 12  # 0..4 runs of 1-3 beams: 4 on average


def test_no_free_space_and_bad_settings_are_clear_errors():
    full = OccupancyGrid(np.full((20, 20), 100, np.int16), 0.05, (0.0, 0.0, 0.0), source="walls.yaml")
    with pytest.raises(MapError, match="walls.yaml: no free cells"):
        render_map_scans(full, 10, LIDAR, np.random.default_rng(0))
    with pytest.raises(ConfigError, match="dropout_max"):
        SensorRandomization(dropout_max=1.5)
    with pytest.raises(ConfigError, match="range_noise_m"):
        SensorRandomization(range_noise_m=(0.05, 0.01))
    with pytest.raises(ConfigError, match="unknown field"):
        SensorRandomization.from_dict({"noise": 1})
    assert SensorRandomization.from_dict(SensorRandomization().to_dict()) == SensorRandomization()


def test_lidar_spec_from_yaml_or_sequence(tmp_path):
    pytest.importorskip("torch")
    from hybridloc.formats.sequence import write_sequence
    from hybridloc.net.maptrain import load_lidar_spec

    assert load_lidar_spec(None) == LidarSpec()
    (tmp_path / "l.yaml").write_text("lidar:\n  num_beams: 60\n  angle_min_rad: -1.5707963267948966\n"
                                     f"  angle_increment_rad: {math.pi / 59}\n  range_min_m: 0.1\n  range_max_m: 8.0\n"
                                     "  mount_pose: [0.2, 0.0, 0.0]\n")
    assert load_lidar_spec(tmp_path / "l.yaml") == LIDAR
    write_sequence(tmp_path / "seq", LIDAR, None, None, np.arange(3) * 0.1, np.ones((3, 60), np.float32),
                   np.zeros((3, 3)))
    assert load_lidar_spec(tmp_path / "seq") == LIDAR
    (tmp_path / "bad.yaml").write_text("num_beams: 60\nbeams_per_rev: 3\n")
    with pytest.raises(ConfigError, match=r"bad.yaml \(LiDAR\): unknown field"):
        load_lidar_spec(tmp_path / "bad.yaml")
    with pytest.raises(ConfigError, match="no such"):
        load_lidar_spec(tmp_path / "missing.yaml")
