"""Fixtures of the network tests: a tiny configuration and a synthetic room where pose → sensors is exact."""

import numpy as np
import pytest

from hybridloc.net.data import FrameArrays
from hybridloc.net.params import ModelParams, NetParams, TrainParams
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
    n = poses.shape[0]
    u = np.linspace(0, 1, CAMERA.width_px)[None, None, :]
    v = np.linspace(0, 1, CAMERA.height_px)[None, :, None]
    x, y, t = (poses[:, i][:, None, None] for i in range(3))
    shape = (n, CAMERA.height_px, CAMERA.width_px)
    r = np.broadcast_to(0.5 + 0.5 * np.sin(t + 3 * u) * (0.6 + 0.4 * v), shape)
    g = np.broadcast_to(x / ROOM[0] * (0.5 + 0.5 * v), shape)
    b = np.broadcast_to(y / ROOM[1] * (1 - 0.5 * u), shape)
    return (np.stack([r, g, b], -1) * 255).clip(0, 255).astype(np.uint8).reshape(n, CAMERA.height_px,
                                                                                CAMERA.width_px, 3)


def room_poses(n, seed):
    g = np.random.default_rng(seed)
    return np.column_stack([g.uniform(0.5, ROOM[0] - 0.5, n), g.uniform(0.5, ROOM[1] - 0.5, n),
                            g.uniform(-np.pi, np.pi, n)])


@pytest.fixture
def tiny_params():
    def make(mode="fusion", **train_kw):
        tk = dict(epochs=2, batch_size=8, lr=3e-3, warmup_epochs=1, num_threads=1)
        tk.update(train_kw)
        return NetParams(
            model=ModelParams(mode=mode, image_width_px=16, image_height_px=16, image_channels=(4, 8),
                              scan_channels=(4, 8), scan_kernel=3, token_dim=16, attention_heads=2,
                              dropout_p=0.25, head_hidden=(16,)),
            train=TrainParams(**tk), name="tiny")
    return make


@pytest.fixture
def room_arrays():
    """FrameArrays of n synthetic frames (images resized to the tiny model's 16 x 16)."""
    from hybridloc.net.data import resize_images

    def make(n=32, seed=0, images=True):
        poses = room_poses(n, seed)
        imgs = resize_images(room_images(poses), 16, 16) if images else None
        return FrameArrays(imgs, room_ranges(poses), poses, np.zeros(n, dtype=np.int64), ["room"], LIDAR,
                           CAMERA if images else None)
    return make


@pytest.fixture
def room_dataset(tmp_path):
    """A dataset folder with train (2 seqs), val, test sequences of the synthetic room."""
    from hybridloc.formats.sequence import write_dataset_split, write_sequence

    def make(n=24):
        root = tmp_path / "ds"
        names = {"train": ["tr0", "tr1"], "val": ["va0"], "test": ["te0"]}
        for k, name in enumerate(sum(names.values(), [])):
            poses = room_poses(n, 100 + k)
            write_sequence(root / name, LIDAR, CAMERA, None, np.arange(n) * 0.1, room_ranges(poses), poses,
                           gt=poses, images=room_images(poses))
        write_dataset_split(root, **names)
        return root
    return make
