"""Shared helpers of the hybrid tests: a 180-beam LiDAR, predictions with given uncertainty, scans along a path."""

import math

import numpy as np

from hybridloc.geometry import compose
from hybridloc.grid import OccupancyGrid
from hybridloc.hybrid import HybridLocalizer, HybridParams
from hybridloc.mcl import MCLParams
from hybridloc.net.predictor import Prediction
from hybridloc.sensors import LidarSpec, Scan

LIDAR = LidarSpec(num_beams=180, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 180, range_max_m=12.0)


def pred(pose, u_p=0.08, u_q=0.01) -> Prediction:
    """A Prediction at ``pose`` with total position variance u_p (m²) and heading variance u_q."""
    return Prediction(np.asarray(pose, float), u_p, u_q, u_p / 2, u_p / 2, u_q / 2, u_q / 2, u_q)


def localizer(grid, seed=0, n=1000, mcl=None, **sections) -> HybridLocalizer:
    """A HybridLocalizer without a predictor; ``sections`` are HybridParams fields (e.g. move=MoveParams(...))."""
    return HybridLocalizer(grid, None, None, LIDAR, mcl or MCLParams(n_particles=n), HybridParams(**sections),
                           np.random.default_rng(seed))


def scans_along(grid, poses) -> list[Scan]:
    r = grid.raycast_poses(poses, LIDAR.angles, LIDAR.range_max_m)
    return [Scan.from_spec(x.astype(np.float32), LIDAR) for x in r]


def path(n=60) -> np.ndarray:
    """(n, 3) poses from (1, 1, 0), 8 cm forward and 0.02 rad left per step."""
    poses = [np.array([1.0, 1.0, 0.0])]
    for _ in range(n - 1):
        poses.append(compose(poses[-1], np.array([0.08, 0.0, 0.02])))
    return np.array(poses)


def aliased_corridor(res=0.05):
    """A 40 m x 3 m corridor with a 0.3 m x 0.8 m jamb from each wall every 4 m (the lower one 1 m after the
    upper one): places 4 m apart look alike (the ends lie beyond the 12 m LiDAR from the middle)."""
    d = np.zeros((int(3.0 / res), int(40.0 / res)), dtype=np.int16)
    d[:3, :] = d[-3:, :] = 100
    d[:, :3] = d[:, -3:] = 100
    for x in np.arange(2.0, 38.0, 4.0):
        j = int(x / res)
        d[3:19, j:j + 6] = 100
        d[-19:-3, j + 20:j + 26] = 100
    return OccupancyGrid(d, res, (0.0, 0.0, 0.0))
