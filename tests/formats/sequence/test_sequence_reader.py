"""Sequence reader: round trip of every field, lazy frames, refusal of truncated / missing / malformed sequences."""

import numpy as np
import pytest
from seqdata import CAM, LIDAR, MAP

from hybridloc.errors import SequenceError
from hybridloc.formats.sequence import SequenceReader, SequenceWriter, read_sequence, write_sequence


def test_round_trip_all_fields(tmp_path, frames):
    rng = np.random.default_rng(0)
    times, ranges, odom, gt, images = frames(7, rng)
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


def test_truncated_array_is_refused(small_sequence):
    p = small_sequence
    f = p / "images.npy"
    data = f.read_bytes()
    f.write_bytes(data[:-10])
    with pytest.raises(SequenceError, match="images"):
        read_sequence(p)


def test_missing_header_or_array_is_refused(tmp_path, small_sequence):
    p = small_sequence
    (p / "odom.npy").unlink()
    with pytest.raises(SequenceError, match="odom"):
        read_sequence(p)
    (p / "sequence.yaml").unlink()
    with pytest.raises(SequenceError, match="incomplete"):
        read_sequence(p)
    with pytest.raises(SequenceError, match="not found"):
        read_sequence(tmp_path / "nope")


def test_header_frame_count_mismatch_and_corruption(small_sequence):
    p = small_sequence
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
