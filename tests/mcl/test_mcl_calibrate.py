"""Calibration recovers what the simulator drew: the odometry alphas within 20 %, the range noise within 10 %."""

import math

import numpy as np
import pytest

from hybridloc.geometry import compose
from hybridloc.grid import load_map
from hybridloc.mcl import MotionParams
from hybridloc.mcl.calibrate import fit_likelihood_field, fit_motion_noise, fit_range_noise, update_steps
from hybridloc.sensors import LidarSpec
from hybridloc.sim.lidar import LidarNoiseParams, simulate_scan
from hybridloc.sim.odometry import OdometryParams, simulate_odometry


def _drive(n=4000, seed=0):
    """A robot at 8 Hz: 5 cm steps with gentle turns, and an on-the-spot turn every 100 frames."""
    g = np.random.default_rng(seed)
    poses = [np.array([0.0, 0.0, 0.0])]
    for k in range(n - 1):
        step = (0.0, 0.0, 0.15) if k % 100 < 10 else (0.05, 0.0, g.normal(0.0, 0.03))
        poses.append(compose(poses[-1], np.asarray(step)))
    return np.array(poses)


@pytest.mark.parametrize("scale", [0.25, 1.0])
def test_motion_noise_alphas_recovered_within_20_percent(scale):
    gt = _drive()
    sim = OdometryParams(*(a * scale for a in OdometryParams().alphas))
    odom = simulate_odometry(gt, sim, np.random.default_rng(1))
    fit = fit_motion_noise(gt, odom, MotionParams(), steps=np.arange(gt.shape[0]))
    got = np.array([fit.values[f"alpha{i}"] for i in range(1, 5)])
    np.testing.assert_allclose(got, sim.alphas, rtol=0.2)  # measured within 7 %
    assert all(0 < fit.std[f"alpha{i}"] < 0.2 * fit.values[f"alpha{i}"] for i in range(1, 5))


def test_update_steps_follow_the_thresholds():
    o = np.array([[0, 0, 0], [0.03, 0, 0], [0.06, 0, 0], [0.06, 0, 0.04], [0.06, 0, 0.12], [0.2, 0, 0.12]], float)
    assert update_steps(o, 0.05, 0.05).tolist() == [0, 2, 4, 5]


def test_range_noise_and_hit_share_recovered(lab_map_path):
    grid = load_map(lab_map_path)
    lidar = LidarSpec(num_beams=360, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 360, range_max_m=12.0)
    noise = LidarNoiseParams(sigma_m=0.01, sigma_rel=0.005)
    g = np.random.default_rng(2)
    poses = grid.sample_free_poses(300, g, 0.3)
    ranges = np.stack([simulate_scan(grid, p, lidar, noise, g) for p in poses])
    rn = fit_range_noise(grid, poses, ranges, lidar, bin_m=1.0)
    assert rn.values["sigma0_m"] == pytest.approx(0.01, rel=0.1)  # measured 1-2 % off
    assert rn.values["sigma1"] == pytest.approx(0.005, rel=0.1)
    lf = fit_likelihood_field(grid, poses, ranges, lidar)
    assert lf.values["hit_share"] > 0.95 and lf.values["z_hit"] == pytest.approx(lf.values["hit_share"])
    assert 0.01 < lf.values["sigma_hit_m"] < 0.06  # range noise 1-5 cm, cells of 5 cm
