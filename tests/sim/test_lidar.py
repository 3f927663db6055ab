"""Simulated LiDAR: hand-computed ranges on a tiny map, agreement with ray casting within noise, people."""

from __future__ import annotations

import numpy as np
import pytest

from hybridloc.errors import ConfigError
from hybridloc.grid import OccupancyGrid
from hybridloc.sensors import LidarSpec
from hybridloc.sim.lidar import LidarNoiseParams, people_ranges, people_ranges_reference, simulate_scan, true_ranges
from hybridloc.sim.worlds import load_world

NO_ERRORS = LidarNoiseParams(sigma_m=0.0, sigma_rel=0.0, p_dropout=0.0, p_dropout_far=0.0, p_max=0.0, p_rand=0.0)


def _box_room():
    """5 x 5 m at 0.05 m: walls of one cell on every side; free inside."""
    d = np.zeros((100, 100), np.int16)
    d[0, :] = d[-1, :] = d[:, 0] = d[:, -1] = 100
    return OccupancyGrid(d, 0.05, (0.0, 0.0, 0.0))


def test_hand_computed_ranges_and_mount_pose():
    g = _box_room()
    spec = LidarSpec(num_beams=4, angle_min_rad=0.0, angle_increment_rad=np.pi / 2, range_max_m=12.0)
    # walls' inner faces at x = 0.05, x = 4.95, y = 0.05, y = 4.95
    r = true_ranges(g, (1.0, 2.0, 0.0), spec)
    np.testing.assert_allclose(r, [3.95, 2.95, 0.95, 1.95], atol=1e-9)
    mounted = LidarSpec(num_beams=4, angle_min_rad=0.0, angle_increment_rad=np.pi / 2, mount_pose=(0.5, 0.0, np.pi))
    # robot at (1, 2) facing +y: the sensor sits at (1, 2.5) facing -y
    r = true_ranges(g, (1.0, 2.0, np.pi / 2), mounted)
    np.testing.assert_allclose(r, [2.45, 3.95, 2.45, 0.95], atol=1e-9)
    short = LidarSpec(num_beams=4, angle_min_rad=0.0, angle_increment_rad=np.pi / 2, range_max_m=2.0)
    r = true_ranges(g, (1.0, 2.0, 0.0), short)
    assert np.isinf(r[0]) and np.isinf(r[1]) and r[2] == pytest.approx(0.95)


def test_people_are_hit_analytically():
    g = _box_room()
    spec = LidarSpec(num_beams=2, angle_min_rad=0.0, angle_increment_rad=np.pi)
    r = true_ranges(g, (1.0, 2.5, 0.0), spec, people_xy=np.array([[3.0, 2.5]]), people_r=np.array([0.25]))
    np.testing.assert_allclose(r, [1.75, 0.95], atol=1e-9)
    # a beam grazing past the circle at 0.3 m lateral offset misses it
    r = true_ranges(g, (1.0, 2.2, 0.0), spec, people_xy=np.array([[3.0, 2.5]]), people_r=np.array([0.25]))
    assert r[0] == pytest.approx(3.95)
    # a sensor inside a person ignores that person
    r = true_ranges(g, (1.0, 2.5, 0.0), spec, people_xy=np.array([[1.1, 2.5]]), people_r=np.array([0.25]))
    assert r[0] == pytest.approx(3.95)


def test_scans_agree_with_raycasting_within_noise():
    world = load_world("restaurant")
    g = world.grid
    spec = LidarSpec(mount_pose=(0.1, 0.0, 0.0))
    noise = LidarNoiseParams()
    rng = np.random.default_rng(4)
    poses = g.sample_free_poses(30, rng, clearance_m=0.4)
    z_all, drop, n_hit = [], 0, 0
    for p in poses:
        scan = simulate_scan(g, p, spec, noise, rng)
        from hybridloc.geometry import compose

        ref = g.raycast_poses(compose(p, np.array(spec.mount_pose))[None], spec.angles, spec.range_max_m)[0]
        hit = ref < spec.range_max_m
        ok = hit & np.isfinite(scan) & (scan < spec.range_max_m)
        sig = noise.sigma_m + noise.sigma_rel * ref
        z_all.append((scan[ok] - ref[ok]) / sig[ok])
        drop += int(np.isnan(scan[hit]).sum())
        n_hit += int(hit.sum())
        assert scan.dtype == np.float32 and scan.shape == (spec.num_beams,)
    z = np.concatenate(z_all)
    # the Gaussian core: |z| < 3 for all but the random readings (p_rand) and the tails
    assert np.mean(np.abs(z) < 3) > 0.99
    core = z[np.abs(z) < 5]
    assert core.std() == pytest.approx(1.0, abs=0.05)
    assert abs(core.mean()) < 0.03
    # dropout rate: p_dropout + p_dropout_far * r / range_max, averaged over hits (between 1 % and 6 %)
    assert 0.01 < drop / n_hit < 0.06


def test_error_mix_rates():
    g = _box_room()
    spec = LidarSpec(num_beams=2000, range_max_m=12.0)
    rng = np.random.default_rng(0)
    noise = LidarNoiseParams(sigma_m=0.0, sigma_rel=0.0, p_dropout=0.1, p_dropout_far=0.0, p_max=0.2, p_rand=0.05)
    s = np.concatenate([simulate_scan(g, (2.5, 2.5, 0.0), spec, noise, rng) for _ in range(10)])
    assert np.mean(np.isnan(s)) == pytest.approx(0.1, abs=0.01)
    assert np.mean(s == np.float32(12.0)) == pytest.approx(0.2, abs=0.015)
    exact = simulate_scan(g, (2.5, 2.5, 0.0), spec, NO_ERRORS, rng)
    ref = true_ranges(g, (2.5, 2.5, 0.0), spec).astype(np.float32)
    np.testing.assert_array_equal(exact, ref)


@pytest.mark.parametrize("field, value", [("sigma_m", -1.0), ("p_dropout", 1.5), ("p_rand", float("nan"))])
def test_bad_noise_params(field, value):
    with pytest.raises(ConfigError, match=field):
        LidarNoiseParams(**{field: value})


def test_true_ranges_equal_the_numpy_references():
    """Walls through the grid walk's reference, people through the circle kernel's reference."""
    from hybridloc.geometry import compose
    from hybridloc.raycast import cast_fans_reference

    g = load_world("office").grid
    spec = LidarSpec(mount_pose=(0.12, -0.03, 0.2))
    rng = np.random.default_rng(9)
    poses = g.sample_free_poses(15, rng, clearance_m=0.3)
    poses[0, 2] = np.pi
    res = g.resolution
    for p in poses:
        s = compose(p, np.array(spec.mount_pose))
        cells = ((s[:2] - np.asarray(g.origin[:2])) / res)[None]
        ref = cast_fans_reference(cells, s[2:], spec.angles, spec.range_max_m / res, g.occupied_u8)[0] * res
        ref[ref >= spec.range_max_m] = np.inf
        np.testing.assert_array_equal(true_ranges(g, p, spec), ref)
        people_xy, people_r = s[:2] + rng.uniform(-3, 3, (4, 2)), rng.uniform(0.15, 0.3, 4)
        got = true_ranges(g, p, spec, people_xy, people_r)
        ref = true_ranges(g, p, spec)
        people_ranges_reference(float(s[0]), float(s[1]), float(s[2]), spec.angles, people_xy, people_r, ref)
        ref[ref >= spec.range_max_m] = np.inf
        assert got.tobytes() == ref.tobytes()


def test_people_kernel_equals_reference():
    rng = np.random.default_rng(3)
    beams = np.linspace(-np.pi, np.pi, 720, endpoint=False)
    shortened = 0
    for _ in range(50):
        xy, r = rng.uniform(-4, 4, (6, 2)), rng.uniform(0.1, 0.5, 6)
        xy[0] = (0.05, 0.0)  # a circle around the sensor: ignored
        sth = float(rng.choice([np.pi, -np.pi, rng.uniform(-np.pi, np.pi)]))
        got = np.where(rng.random(720) < 0.5, np.inf, rng.uniform(0, 8, 720))
        ref, before = got.copy(), got.copy()
        people_ranges(0.0, 0.0, sth, beams, xy, r, got)
        people_ranges_reference(0.0, 0.0, sth, beams, xy, r, ref)
        assert got.tobytes() == ref.tobytes()
        shortened += int(np.sum(got < before))
    assert shortened > 500
    people_ranges(0.0, 0.0, 0.0, beams, np.zeros((0, 2)), np.zeros(0), got)  # no people: no change
    assert got.tobytes() == ref.tobytes()
