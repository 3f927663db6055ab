from pathlib import Path

import numpy as np
import pytest

from hybridloc.formats.rosbag import BagData
from hybridloc.sensors import LidarSpec

DATA = Path(__file__).resolve().parents[1] / "data" / "intel"


@pytest.fixture
def intel_sample() -> Path:
    return DATA


def synthetic_bag_data(rng, n=12, with_images=True) -> BagData:
    """n scans of 16 beams at 10 Hz from t = 1000 s (one inf, one NaN range), odometry at the scan
    stamps sweeping theta from -3.0 to 3.1 rad, and (optionally) one 6 x 8 RGB image per scan."""
    lidar = LidarSpec(num_beams=16, angle_min_rad=-1.0, angle_increment_rad=0.125, range_min_m=0.05,
                      range_max_m=10.0, mount_pose=(0.2, 0.0, 0.1), rate_hz=10.0)
    t = 1000.0 + 0.1 * np.arange(n)
    ranges = rng.uniform(0.5, 9.0, (n, 16)).astype(np.float32)
    ranges[0, 3] = np.inf
    ranges[1, 4] = np.nan
    theta = np.linspace(-3.0, 3.1, n)
    odom = np.column_stack([np.linspace(0, 2, n), np.linspace(1, -1, n), theta])
    imgs = rng.integers(0, 256, (n, 6, 8, 3), dtype=np.uint8) if with_images else None
    return BagData(lidar=lidar, scan_frame="laser", scan_stamps=t, ranges=ranges, odom_frame="odom",
                   odom_child_frame="base_link", odom_stamps=t.copy(), odom_poses=odom,
                   image_stamps=t.copy() if with_images else np.zeros(0), images=imgs)


@pytest.fixture
def bag_data():
    """Factory ``bag_data(rng, n=12, with_images=True)`` of synthetic :class:`BagData` (see synthetic_bag_data)."""
    return synthetic_bag_data
