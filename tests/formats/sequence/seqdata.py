"""Sensors, a map and frames shared by the sequence-format tests (imported by their modules and conftest)."""

from pathlib import Path

import numpy as np

from hybridloc.sensors import CameraSpec, LidarSpec

LIDAR = LidarSpec(num_beams=8, angle_min_rad=-np.pi, angle_increment_rad=2 * np.pi / 8, range_max_m=5.0,
                  mount_pose=(0.1, 0.0, 0.0))
CAM = CameraSpec(width_px=6, height_px=4)
MAP = Path(__file__).resolve().parents[3] / "maps" / "lab_small.yaml"


def make_frames(n, rng):
    """n frames for LIDAR and CAM: times (n,) at 8 Hz, ranges (n, 8) with one NaN and one inf,
    odom and gt (n, 3), images (n, 4, 6, 3)."""
    times = np.arange(n) * 0.125
    ranges = rng.uniform(0.0, 6.0, (n, 8)).astype(np.float32)
    ranges[0, 0] = np.nan
    ranges[1, 1] = np.inf
    odom = rng.normal(size=(n, 3))
    gt = rng.normal(size=(n, 3))
    images = rng.integers(0, 256, (n, 4, 6, 3), dtype=np.uint8)
    return times, ranges, odom, gt, images
