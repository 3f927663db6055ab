"""A small dataset in the lab map: ray-cast scans along gentle arcs, odometry = ground truth (no drift).

Shared by the experiment tests (tests/eval) and the job tests (tests/apps).
"""

import math

import numpy as np

from hybridloc.formats import SequenceWriter, read_sequence
from hybridloc.formats.sequence import write_dataset_split
from hybridloc.geometry import compose
from hybridloc.sensors import LidarSpec

LAB_LIDAR = LidarSpec(num_beams=90, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 90, range_max_m=10.0)


def lab_sequences(root, grid, n: int = 2, frames: int = 160, map_path=None) -> list:
    """n sequences s0, s1, ... of ``frames`` steps at 8 Hz written under ``root``; returns their readers."""
    rng = np.random.default_rng(3)
    seqs = []
    for s in range(n):
        pose = np.array([1.5 + 3 * s, 1.5, 0.4])  # in free space, 0.5 m or more from a wall
        gt = []
        for _ in range(frames):
            step = np.array([0.05, 0.0, 0.03 * np.sin(len(gt) / 15.0)])
            nxt = compose(pose, step)
            if not grid.is_free(nxt[None, :2])[0] or grid.distance_at(nxt[None, :2])[0] < 0.3:
                step = np.array([0.0, 0.0, 0.3])
                nxt = compose(pose, step)
            pose = nxt
            gt.append(pose.copy())
        gt = np.array(gt)
        # a robot that stands in free space and moves (s0 used to start inside a wall and only turn on the spot)
        assert grid.is_free(gt[:, :2]).all() and np.hypot(*(gt[-1, :2] - gt[0, :2])) > 1.0
        ranges = grid.raycast_poses(gt, LAB_LIDAR.angles, LAB_LIDAR.range_max_m) + rng.normal(0, 0.01, (frames, 90))
        with SequenceWriter(root / f"s{s}", LAB_LIDAR, None, map_path) as w:
            for k in range(frames):
                w.append(k / 8.0, ranges[k].astype(np.float32), gt[k], gt=gt[k])
        seqs.append(read_sequence(root / f"s{s}"))
    return seqs


def lab_dataset(root, grid, map_path, n: int = 2, frames: int = 160):
    """A dataset folder: ``n`` lab sequences naming ``map_path``, all in the test split."""
    seqs = lab_sequences(root, grid, n, frames, map_path)
    write_dataset_split(root, test=[s.name for s in seqs])
    return root
