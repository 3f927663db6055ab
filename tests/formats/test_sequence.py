"""The sequence format: round trip, lazy frames, refusal of truncated / killed / malformed sequences."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from hybridloc.errors import InputError, SequenceError
from hybridloc.formats.sequence import (
    Dataset,
    SequenceReader,
    SequenceWriter,
    is_sequence_dir,
    read_sequence,
    write_dataset_split,
    write_sequence,
)
from hybridloc.sensors import CameraSpec, LidarSpec

LIDAR = LidarSpec(num_beams=8, angle_min_rad=-np.pi, angle_increment_rad=2 * np.pi / 8, range_max_m=5.0,
                  mount_pose=(0.1, 0.0, 0.0))
CAM = CameraSpec(width_px=6, height_px=4)
MAP = Path(__file__).resolve().parents[2] / "maps" / "lab_small.yaml"


def _frames(n, rng):
    times = np.arange(n) * 0.125
    ranges = rng.uniform(0.0, 6.0, (n, 8)).astype(np.float32)
    ranges[0, 0] = np.nan
    ranges[1, 1] = np.inf
    odom = rng.normal(size=(n, 3))
    gt = rng.normal(size=(n, 3))
    images = rng.integers(0, 256, (n, 4, 6, 3), dtype=np.uint8)
    return times, ranges, odom, gt, images


def test_round_trip_all_fields(tmp_path):
    rng = np.random.default_rng(0)
    times, ranges, odom, gt, images = _frames(7, rng)
    p = write_sequence(tmp_path / "seq_a", LIDAR, CAM, MAP, times, ranges, odom, gt, images,
                       meta={"world": "lab", "seed": np.int64(3), "alphas": np.array([0.1, 0.2])})
    r = read_sequence(p)
    assert isinstance(r, SequenceReader) and len(r) == 7 and r.name == "seq_a"
    assert r.lidar == LIDAR and r.camera == CAM
    assert r.map_path == MAP
    assert r.meta == {"world": "lab", "seed": 3, "alphas": [0.1, 0.2]}
    np.testing.assert_array_equal(r.times, times)
    np.testing.assert_array_equal(r.ranges, ranges)  # NaN/inf kept bit for bit
    np.testing.assert_array_equal(r.odom, odom)
    np.testing.assert_array_equal(r.gt, gt)
    np.testing.assert_array_equal(r.images, images)
    assert r.ranges.dtype == np.float32 and isinstance(r.ranges, np.memmap)
    f = r[3]
    assert f.index == 3 and f.t == 0.375 and f.scan.stamp == 0.375
    np.testing.assert_array_equal(f.scan.ranges, ranges[3])
    assert f.scan.angle_increment == LIDAR.angle_increment_rad and f.scan.range_max == 5.0
    np.testing.assert_array_equal(f.image, images[3])
    np.testing.assert_array_equal(f.odom, odom[3])
    np.testing.assert_array_equal(f.gt, gt[3])
    assert r[-1].index == 6
    assert [fr.index for fr in r] == list(range(7))
    assert not r[0].scan.valid[0] and not r[1].scan.valid[1]
    r.verify()
    with pytest.raises(IndexError):
        r[7]


def test_no_camera_no_gt_no_map(tmp_path):
    with SequenceWriter(tmp_path / "s", LIDAR, None, None) as w:
        w.append(0.0, np.ones(8), [0, 0, 0])
        w.append(0.0, np.ones(8), [1, 0, 0])  # equal stamps are allowed
    r = SequenceReader(tmp_path / "s")
    assert r.camera is None and r.images is None and r.gt is None and r.map_path is None
    f = r[1]
    assert f.image is None and f.gt is None and f.odom[0] == 1.0


def test_same_input_same_bytes(tmp_path):
    for name in ("a", "b"):
        rng = np.random.default_rng(5)
        d = tmp_path / name
        d.mkdir()
        write_sequence(d / "seq", LIDAR, CAM, MAP, *_frames(4, rng), meta={"k": 1})
    for f in sorted(os.listdir(tmp_path / "a" / "seq")):
        assert (tmp_path / "a" / "seq" / f).read_bytes() == (tmp_path / "b" / "seq" / f).read_bytes(), f


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"ranges": np.ones(7)}, "ranges must be 8"),
        ({"odom": [0, 0]}, "odom"),
        ({"odom": [0, np.nan, 0]}, "finite"),
        ({"image": np.zeros((4, 6, 3), np.float32)}, "image must be uint8"),
        ({"image": None}, "needs an image"),
        ({"t": float("nan")}, "finite"),
        ({"t": -1.0}, "earlier"),
        ({"gt": None}, "gt given for some"),
    ],
)
def test_bad_frames_are_refused_and_leave_nothing(tmp_path, kwargs, match):
    good = {"t": 0.0, "ranges": np.ones(8), "odom": [0, 0, 0], "gt": [0, 0, 0],
            "image": np.zeros((4, 6, 3), np.uint8)}
    with pytest.raises(InputError, match=match), SequenceWriter(tmp_path / "s", LIDAR, CAM, MAP) as w:
        w.append(**good)
        w.append(**{**good, **kwargs})
    assert not (tmp_path / "s").exists()
    assert os.listdir(tmp_path) == []  # the partial directory was removed too


def test_exception_keeps_the_old_sequence(tmp_path):
    rng = np.random.default_rng(1)
    write_sequence(tmp_path / "s", LIDAR, None, None, *_frames(3, rng)[:3])
    with pytest.raises(RuntimeError), SequenceWriter(tmp_path / "s", LIDAR, None, None) as w:
        w.append(0.0, np.ones(8), [0, 0, 0])
        raise RuntimeError("boom")
    assert len(read_sequence(tmp_path / "s")) == 3


def test_empty_sequence_is_refused(tmp_path):
    with pytest.raises(SequenceError, match="no frames"), SequenceWriter(tmp_path / "s", LIDAR, None, None):
        pass
    assert not (tmp_path / "s").exists()


def _write_small(tmp_path, n=5):
    return write_sequence(tmp_path / "s", LIDAR, CAM, MAP, *_frames(n, np.random.default_rng(2)))


def test_truncated_array_is_refused(tmp_path):
    p = _write_small(tmp_path)
    f = p / "images.npy"
    data = f.read_bytes()
    f.write_bytes(data[:-10])
    with pytest.raises(SequenceError, match="images"):
        read_sequence(p)


def test_missing_header_or_array_is_refused(tmp_path):
    p = _write_small(tmp_path)
    (p / "odom.npy").unlink()
    with pytest.raises(SequenceError, match="odom"):
        read_sequence(p)
    (p / "sequence.yaml").unlink()
    with pytest.raises(SequenceError, match="incomplete"):
        read_sequence(p)
    with pytest.raises(SequenceError, match="not found"):
        read_sequence(tmp_path / "nope")


def test_header_frame_count_mismatch_and_corruption(tmp_path):
    p = _write_small(tmp_path)
    h = (p / "sequence.yaml").read_text()
    (p / "sequence.yaml").write_text(h.replace("num_frames: 5", "num_frames: 4"))
    with pytest.raises(SequenceError, match="shape"):
        read_sequence(p)
    (p / "sequence.yaml").write_text(h)
    raw = bytearray((p / "ranges.npy").read_bytes())
    raw[-1] ^= 0xFF
    (p / "ranges.npy").write_bytes(bytes(raw))
    r = read_sequence(p)  # sizes still agree: only the checksum can tell
    with pytest.raises(SequenceError, match="checksum"):
        r.verify()
    (p / "sequence.yaml").write_text("format: something-else\n")
    with pytest.raises(SequenceError, match="not a hybridloc-sequence"):
        read_sequence(p)
    (p / "sequence.yaml").write_text(": : :\n  - [")
    with pytest.raises(SequenceError, match="unreadable"):
        read_sequence(p)


_KILL_SCRIPT = textwrap.dedent(
    """
    import sys, numpy as np
    from hybridloc.formats.sequence import SequenceWriter
    from hybridloc.sensors import LidarSpec
    with SequenceWriter(sys.argv[1], LidarSpec(num_beams=8, angle_increment_rad=0.7), None, None) as w:
        i = 0
        while True:
            w.append(i * 0.1, np.ones(8), [i, 0, 0])
            i += 1
            if i == 50:
                print("writing", flush=True)
    """
)


def test_killed_writer_leaves_no_valid_sequence(tmp_path):
    out = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-c", _KILL_SCRIPT, str(out)], stdout=subprocess.PIPE,
                            cwd=Path(__file__).resolve().parents[2])
    try:
        assert proc.stdout.readline().strip() == b"writing"
        time.sleep(0.2)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
    assert proc.returncode == -signal.SIGKILL
    assert not out.exists()
    partial = [p for p in tmp_path.iterdir()]
    assert len(partial) == 1 and partial[0].name.startswith(".killed.") and partial[0].name.endswith(".partial")
    assert not is_sequence_dir(partial[0])
    with pytest.raises(SequenceError, match="cut off"):
        read_sequence(partial[0])
    with pytest.raises(SequenceError):
        read_sequence(out)


def test_dataset_split(tmp_path):
    rng = np.random.default_rng(3)
    for n in ("s0", "s1", "s2"):
        write_sequence(tmp_path / n, LIDAR, None, None, *_frames(2 + int(n[1]), rng)[:3])
    write_dataset_split(tmp_path, train=["s0", "s1"], val=[], test=["s2"], meta={"world": "lab"})
    ds = Dataset(tmp_path)
    assert ds.path == tmp_path
    assert ds.split_names("train") == ["s0", "s1"] and ds.split_names("val") == []
    assert [len(s) for s in ds.sequences("train")] == [2, 3]
    assert ds.num_frames("test") == 4
    assert ds.split_names("all") == ["s0", "s1", "s2"]
    assert ds.meta == {"world": "lab"}
    with pytest.raises(InputError, match="unknown split"):
        ds.split_names("training")
    with pytest.raises(InputError, match="both"):
        write_dataset_split(tmp_path, train=["s0"], test=["s0"])
    write_dataset_split(tmp_path, train=["s0", "missing"])
    with pytest.raises(SequenceError, match="missing"):
        Dataset(tmp_path)
    with pytest.raises(SequenceError, match="split.yaml"):
        Dataset(tmp_path / "s0")
