"""The synthetic room of the network tests: pose -> sensors is exact (ranges analytic, images encode the pose)."""

import numpy as np
from pose_images import pose_coded_images

from hybridloc.sensors import CameraSpec, LidarSpec

BEAMS = 64
LIDAR = LidarSpec(num_beams=BEAMS, angle_min_rad=-np.pi, angle_increment_rad=2 * np.pi / BEAMS,
                  range_min_m=0.05, range_max_m=8.0)
CAMERA = CameraSpec(width_px=32, height_px=24)
ROOM = (6.0, 4.0)


def room_ranges(poses):
    """Analytic ranges (N, B) from poses (N, 3) inside the box [0, 6] x [0, 4]."""
    a = poses[:, 2:3] + LIDAR.angles[None]
    c, s = np.cos(a), np.sin(a)
    with np.errstate(divide="ignore"):
        tx = np.where(c > 0, (ROOM[0] - poses[:, :1]) / c, np.where(c < 0, -poses[:, :1] / c, np.inf))
        ty = np.where(s > 0, (ROOM[1] - poses[:, 1:2]) / s, np.where(s < 0, -poses[:, 1:2] / s, np.inf))
    return np.minimum(tx, ty).astype(np.float32)


def room_images(poses):
    """(N, 24, 32, 3) uint8 images whose colours encode the pose (a smooth function of x, y, θ)."""
    return pose_coded_images(poses, CAMERA.width_px, CAMERA.height_px, ROOM)


def room_poses(n, seed):
    g = np.random.default_rng(seed)
    return np.column_stack([g.uniform(0.5, ROOM[0] - 0.5, n), g.uniform(0.5, ROOM[1] - 0.5, n),
                            g.uniform(-np.pi, np.pi, n)])
