"""Fixtures of the network tests: a tiny configuration and a synthetic room where pose → sensors is exact."""

import sys
from pathlib import Path

import numpy as np
import pytest

from hybridloc.net.data import FrameArrays
from hybridloc.net.params import ModelParams, NetParams, TrainParams

sys.path.insert(0, str(Path(__file__).resolve().parent))

from netroom import CAMERA, LIDAR, ROOM, room_images, room_poses, room_ranges  # noqa: E402,F401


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
def tiny_config(tiny_params, tmp_path):
    """Write ``tiny_params(mode, **train_kw)`` as a config file (``net:`` section) and return its path."""
    import yaml

    from hybridloc.config import params_to_dict

    def make(mode="fusion", **train_kw):
        cfg = tmp_path / "tiny.yaml"
        cfg.write_text(yaml.safe_dump({"net": params_to_dict(tiny_params(mode, **train_kw))}))
        return cfg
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
