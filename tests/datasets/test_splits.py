"""A joined log cut in time into a dataset folder, with and without images rendered at the ground truth."""

import numpy as np
import pytest

from hybridloc.datasets.intel import build_intel
from hybridloc.datasets.splits import write_real_dataset
from hybridloc.errors import InputError
from hybridloc.mapping import MapBuildParams, build_map
from hybridloc.sensors import CameraSpec
from hybridloc.sim.camera import Renderer, random_lighting
from hybridloc.sim.worlds import load_world


def test_write_real_dataset_splits_in_time(intel_sample, tmp_path):
    rl = build_intel(intel_sample / "intel_sample.bag", intel_sample / "intel_sample.gfs.log")
    ds = write_real_dataset(rl, tmp_path / "ds", fractions=(0.5, 0.25, 0.25))
    inside = np.nonzero(rl.gt_inside)[0]  # scans 168 .. 632
    assert inside[0] == 168 and inside[-1] == 632
    seqs = {s: ds.sequences(s)[0] for s in ("train", "val", "test")}
    # 465 frames: cuts at round(232.5) = 232 and round(348.75) = 349
    assert [len(seqs[s]) for s in ("train", "val", "test")] == [232, 117, 116]
    assert seqs["train"].times[-1] < seqs["val"].times[0] <= seqs["val"].times[-1] < seqs["test"].times[0]
    np.testing.assert_allclose(seqs["test"].gt[-1], rl.gt[632])
    with pytest.raises(InputError, match="fractions"):
        write_real_dataset(rl, tmp_path / "x", fractions=(0.5, 0.5, 0.5))


def test_write_real_dataset_renders_images_at_ground_truth(intel_sample, tmp_path):
    rl = build_intel(intel_sample / "intel_sample.bag", intel_sample / "intel_sample.gfs.log")
    rl.gt_inside[:] = False
    rl.gt_inside[200:230] = True  # 30 frames are enough
    # a map of this sample, built from its own ground truth
    m = build_map(rl.gt[rl.gt_inside], rl.ranges[rl.gt_inside], rl.lidar, MapBuildParams(resolution_m=0.1))
    m.save(tmp_path / "m.yaml")
    cam = CameraSpec(width_px=32, height_px=24)
    ds = write_real_dataset(rl, tmp_path / "ds", map_yaml=tmp_path / "m.yaml", camera=cam, render_seed=3)
    train = ds.sequences("train")[0]
    assert train.images.shape == (18, 24, 32, 3) and train.camera.width_px == 32
    # the image of a frame is the render at its ground-truth pose (same world, no noise: close)
    ref = Renderer(load_world(str(tmp_path / "m.yaml"), seed=3), cam)
    light = random_lighting(np.random.default_rng(3))
    clean = ref.render(train.gt[0], light)
    got = np.asarray(train.images[0], int)
    assert np.abs(clean.astype(int) - got).mean() < 6.0  # pixel noise sigma 3
    turned = ref.render(train.gt[0] + [0.0, 0.0, 1.5], light)  # looking elsewhere: clearly different
    assert np.abs(turned.astype(int) - got).mean() > 2 * np.abs(clean.astype(int) - got).mean()
    with pytest.raises(InputError, match="needs map_yaml"):
        write_real_dataset(rl, tmp_path / "x", camera=cam)


def test_split_sequence_cuts_any_sequence_in_time_and_keeps_every_array(tmp_path):
    """10 frames at 0.6 / 0.2 / 0.2: frames 0-5, 6-7, 8-9, with ranges, odometry, ground truth and per-frame
    start angles carried frame for frame; through the CLI as well."""
    from hybridloc.cli.main import main
    from hybridloc.datasets.splits import split_sequence
    from hybridloc.formats.sequence import write_sequence
    from hybridloc.sensors import LidarSpec

    lidar = LidarSpec(num_beams=4)
    k = np.arange(10, dtype=float)
    ranges = (np.arange(40, dtype=np.float32).reshape(10, 4) + 1.0) / 10
    odom = np.column_stack([k, -k, 0.01 * k])
    write_sequence(tmp_path / "log", lidar, None, None, 100.0 + k, ranges, odom, gt=odom + 0.5,
                   angle_min=-np.pi + 0.001 * k)
    ds = split_sequence(tmp_path / "log", tmp_path / "ds", (0.6, 0.2, 0.2))
    got = {s: ds.sequences(s)[0] for s in ("train", "val", "test")}
    assert [got[s].name for s in got] == ["log_train", "log_val", "log_test"]
    assert [len(got[s]) for s in got] == [6, 2, 2]
    np.testing.assert_array_equal(got["val"].times, [106.0, 107.0])
    np.testing.assert_array_equal(got["test"].ranges, ranges[8:])
    np.testing.assert_array_equal(got["test"].gt, odom[8:] + 0.5)
    np.testing.assert_array_equal(got["train"].angle_min, -np.pi + 0.001 * k[:6])
    assert got["test"].meta["first_frame"] == 8
    with pytest.raises(InputError, match="fractions"):
        split_sequence(tmp_path / "log", tmp_path / "bad", (0.6, 0.6, 0.2))
    assert main(["split", "--sequence", str(tmp_path / "log"), "--out", str(tmp_path / "cli"),
                 "--fractions", "0.5", "0.0", "0.5"]) == 0
    from hybridloc.formats.sequence import Dataset

    cli = Dataset(tmp_path / "cli")
    assert cli.split_names("val") == [] and len(cli.sequences("test")[0]) == 5
