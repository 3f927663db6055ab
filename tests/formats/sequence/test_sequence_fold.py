"""fold_angle_offsets: a scan with its own start angle equals a scan with the LidarSpec's start angle
taken from the folded pose (same sensor position, same world angle of every beam)."""

import numpy as np

from hybridloc.formats.sequence import fold_angle_offsets
from hybridloc.geometry import compose, wrap_angle
from hybridloc.sensors import LidarSpec


def test_folded_poses_give_every_beam_its_own_world_ray():
    lidar = LidarSpec(num_beams=5, angle_min_rad=-1.0, angle_increment_rad=0.5, range_min_m=0.1, range_max_m=10,
                      mount_pose=(0.22, -0.05, 0.1))
    rng = np.random.default_rng(0)
    poses = rng.normal(0, 2, (7, 3))
    a0 = -1.0 + rng.uniform(-0.02, 0.02, 7)
    folded = fold_angle_offsets(poses, a0, lidar)
    real = compose(poses, np.asarray(lidar.mount_pose))
    seen = compose(folded, np.asarray(lidar.mount_pose))
    np.testing.assert_allclose(seen[:, :2], real[:, :2], atol=1e-12)  # the sensor stays where it was
    want = real[:, 2:3] + a0[:, None] + 0.5 * np.arange(5)  # each frame's own beam angles
    got = seen[:, 2:3] + lidar.angles[None, :]
    np.testing.assert_allclose(wrap_angle(got - want), 0.0, atol=1e-12)
    np.testing.assert_allclose(fold_angle_offsets(poses, np.full(7, -1.0), lidar), poses, atol=1e-12)
