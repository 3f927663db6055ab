"""A tiny scan + odometry simulator for MCL tests on maps/lab_small.yaml (no hybridloc.sim needed).

Ground truth follows straight segments between waypoints (turning in place at the corners); scans
come from grid.raycast_poses plus Gaussian range noise and random dropouts; odometry integrates
the true increments with multiplicative translation noise and additive rotation noise (drift).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hybridloc.geometry import compose, relative, wrap_angle
from hybridloc.grid import load_map
from hybridloc.sensors import LidarSpec

MAP = Path(__file__).resolve().parents[2] / "maps" / "lab_small.yaml"
LOOP = [(0.3, -0.6), (4.0, -0.6), (4.0, 1.6), (9.5, 1.6), (9.5, 4.6), (6.5, 4.6), (6.5, 1.6),
        (0.3, 1.6), (0.3, -0.6)]


def lab_grid():
    return load_map(MAP)


def trajectory(waypoints=LOOP, step_m: float = 0.05, turn_rad: float = 0.1) -> np.ndarray:
    """Ground-truth poses (F, 3) along the waypoints: steps of step_m, turns of turn_rad in place."""
    wp = np.asarray(waypoints, dtype=float)
    th = float(np.arctan2(*(wp[1] - wp[0])[::-1]))
    out = [(wp[0, 0], wp[0, 1], th)]
    for a, b in zip(wp[:-1], wp[1:]):
        goal = float(np.arctan2(b[1] - a[1], b[0] - a[0]))
        while abs(wrap_angle(goal - th)) > 1e-9:
            th = float(wrap_angle(th + np.clip(wrap_angle(goal - th), -turn_rad, turn_rad)))
            out.append((a[0], a[1], th))
        n = max(1, int(np.ceil(np.hypot(*(b - a)) / step_m)))
        for k in range(1, n + 1):
            p = a + (b - a) * k / n
            out.append((p[0], p[1], th))
    return np.asarray(out)


def noisy_odometry(gt: np.ndarray, rng: np.random.Generator, trans_noise: float = 0.02,
                   rot_noise_rad: float = 0.005, start=(10.0, -3.0, 0.5)) -> np.ndarray:
    """Cumulative odometry (F, 3) in its own frame: true increments with noise, starting at ``start``."""
    odom = [np.asarray(start, dtype=float)]
    for a, b in zip(gt[:-1], gt[1:]):
        d = relative(a, b)
        d = d * np.array([1 + trans_noise * rng.standard_normal(), 1 + trans_noise * rng.standard_normal(), 1.0])
        d[2] = d[2] + rot_noise_rad * rng.standard_normal() * (1.0 + abs(d[2]) / 0.1)
        odom.append(compose(odom[-1], d))
    return np.asarray(odom)


def scans(grid, gt: np.ndarray, lidar: LidarSpec, rng: np.random.Generator, sigma_m: float = 0.01,
          dropout: float = 0.02) -> np.ndarray:
    """Ranges (F, B) float32 from the sensor poses (mount pose honoured), noise and NaN dropouts."""
    sensor = compose(gt, np.asarray(lidar.mount_pose))
    r = grid.raycast_poses(sensor, lidar.angles, lidar.range_max_m)
    r = r + sigma_m * rng.standard_normal(r.shape)
    r[r >= lidar.range_max_m - 1e-6] = np.inf
    r[rng.random(r.shape) < dropout] = np.nan
    return r.astype(np.float32)


LIDAR = LidarSpec(num_beams=360, angle_min_rad=-np.pi, angle_increment_rad=2 * np.pi / 360, range_min_m=0.1,
                  range_max_m=8.0, mount_pose=(0.1, 0.0, 0.0), rate_hz=10.0)
