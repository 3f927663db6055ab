"""CARMEN reader: the real Intel sample, hand-written lines of every kind, truncated/corrupt input."""

import logging
import math

import numpy as np
import pytest

from hybridloc.errors import LogFormatError
from hybridloc.formats.carmen import LaserRecord, OdomRecord, flaser_angles, read_carmen, write_carmen


def test_reads_the_real_intel_sample(intel_sample):
    path = intel_sample / "intel_sample.gfs.log"
    text = path.read_text().splitlines()
    log = read_carmen(path)
    assert len(log.laser("FLASER")) == sum(ln.startswith("FLASER ") for ln in text) == 30
    assert len(log.odom) == sum(ln.startswith("ODOM ") for ln in text)
    first = log.laser("FLASER")[0]
    # the first FLASER line of intel.gfs.log: "FLASER 180 1.09 1.08 1.08 ... 1.22 1.23
    #   0.600266 -0.0320327 -0.354665 0.600266 -0.0320327 -0.354665 32.9068 pippo 32.9068"
    assert first.ranges.shape == (180,) and first.ranges.dtype == np.float32
    assert first.ranges[:3].tolist() == pytest.approx([1.09, 1.08, 1.08])
    assert first.ranges[-2:].tolist() == pytest.approx([1.22, 1.23])
    np.testing.assert_allclose(first.laser_pose, [0.600266, -0.0320327, -0.354665])
    np.testing.assert_allclose(first.robot_pose, first.laser_pose)
    assert first.stamp == pytest.approx(32.9068) and first.host == "pippo"
    assert first.line_no == next(i for i, ln in enumerate(text, 1) if ln.startswith("FLASER"))
    spec = log.lidar_spec()
    assert spec.num_beams == 180
    assert math.degrees(spec.angles[0]) == pytest.approx(-90.0)
    assert math.degrees(spec.angles[-1]) == pytest.approx(89.0)
    arr = log.laser_arrays()
    assert arr["ranges"].shape == (30, 180) and arr["laser_poses"].shape == (30, 3)
    # the 81.83 m "no return" code is kept as a number and falls outside the spec's range
    assert np.any(arr["ranges"] >= 81.83)
    assert spec.range_max_m == pytest.approx(81.83)


def test_flaser_angle_convention():
    assert flaser_angles(180) == (-math.pi / 2, math.pi / 180)
    assert flaser_angles(181) == (-math.pi / 2, math.pi / 180)
    assert flaser_angles(361) == (-math.pi / 2, math.pi / 360)


def test_every_message_kind(tmp_path):
    p = tmp_path / "all.log"
    p.write_text(
        "# comment line\n"
        "PARAM robot_front_laser_max 50.0 nohost 0.0\n"
        "ODOM 1.5 -2 0.25 0.3 0.1 0 100.5 host 0.5\n"
        "FLASER 3 1 2 inf 0.1 0.2 0.3 1.1 1.2 1.3 101.0 host 1.0\n"
        "RLASER 2 4 5 0 0 3.0 0 0 3.0 102.0 host 2.0\n"
        "ROBOTLASER1 0 -1.0 2.0 0.5 30.0 0.01 0 5 1 2 3 4 5 2 9 9 "
        "0.5 0.6 0.7 0.4 0.5 0.6 0.1 0.0 0.2 0.3 0.0 103.0 host 3.0\n"
        "RAWLASER2 0 -0.5 1.0 0.25 8.0 0.01 0 4 1 1 1 1 0 104.0 host 4.0\n"
        "NEFF 12.5\n"
    )
    log = read_carmen(p)
    assert [r.kind for r in log.lasers] == ["FLASER", "RLASER", "ROBOTLASER1", "RAWLASER2"]
    (o,) = log.odom
    assert isinstance(o, OdomRecord)
    np.testing.assert_allclose(o.pose, [1.5, -2.0, 0.25])
    assert (o.tv, o.rv, o.accel, o.stamp, o.logger_stamp) == (0.3, 0.1, 0.0, 100.5, 0.5)
    f = log.lasers[0]
    assert f.ranges[:2].tolist() == [1.0, 2.0] and np.isnan(f.ranges[2])  # inf -> NaN (no return)
    np.testing.assert_allclose(f.laser_pose, [0.1, 0.2, 0.3])
    np.testing.assert_allclose(f.robot_pose, [1.1, 1.2, 1.3])
    r = log.lasers[2]
    assert r.angle_min_rad == -1.0 and r.angle_increment_rad == 0.5 and r.range_max_m == 30.0
    assert r.ranges.tolist() == [1, 2, 3, 4, 5]
    np.testing.assert_allclose(r.laser_pose, [0.5, 0.6, 0.7])
    np.testing.assert_allclose(r.robot_pose, [0.4, 0.5, 0.6])
    assert r.stamp == 103.0
    spec = log.lidar_spec("ROBOTLASER1")
    assert spec.num_beams == 5 and spec.range_max_m == 30.0
    raw = log.lasers[3]
    assert raw.laser_pose is None and raw.ranges.shape == (4,) and raw.stamp == 104.0


def test_truncated_last_line_names_file_and_line(intel_sample, tmp_path):
    text = (intel_sample / "intel_sample.gfs.log").read_text()
    lines = text.splitlines(keepends=True)
    last_flaser = max(i for i, ln in enumerate(lines) if ln.startswith("FLASER"))
    cut = "".join(lines[:last_flaser]) + lines[last_flaser][: len(lines[last_flaser]) // 2]
    p = tmp_path / "cut.log"
    p.write_text(cut)
    with pytest.raises(LogFormatError, match=rf"cut.log:{last_flaser + 1}: malformed FLASER.*truncated last line"):
        read_carmen(p)


def test_non_strict_skips_with_warning(intel_sample, tmp_path, caplog):
    lines = (intel_sample / "intel_sample.gfs.log").read_text().splitlines(keepends=True)
    i = next(k for k, ln in enumerate(lines) if ln.startswith("FLASER"))
    toks = lines[i].split()
    toks[5] = "1.2x"
    lines[i] = " ".join(toks) + "\n"
    p = tmp_path / "bad.log"
    p.write_text("".join(lines))
    with pytest.raises(LogFormatError, match=rf"bad.log:{i + 1}: .*range reading is not a number: '1.2x'"):
        read_carmen(p)
    with caplog.at_level(logging.WARNING):
        log = read_carmen(p, strict=False)
    assert len(log.laser()) == 29 and log.skipped[0][0] == i + 1
    assert f"bad.log:{i + 1}" in caplog.text


@pytest.mark.parametrize(
    "line, what",
    [
        ("FLASER 3 1 2\n", "expected 3 range readings"),
        ("FLASER x 1 2 3\n", "num_readings"),
        ("FLASER 2 1 2 0 0 0 0 0 0 1.0 host\n", "3 trailing fields"),
        ("FLASER 2 1 2 0 0 nan 0 0 0 1.0 host 1.0\n", "not finite"),
        ("ODOM 1 2 3 0 0 0 5.0 host\n", "expected 10 fields"),
        ("ROBOTLASER1 0 -1 2 0.5 30 0.01 0 3 1 2\n", "expected 3 range readings"),
    ],
)
def test_corrupt_lines(tmp_path, line, what):
    p = tmp_path / "c.log"
    p.write_text("ODOM 0 0 0 0 0 0 1.0 h 1.0\n" + line)
    with pytest.raises(LogFormatError, match=rf"c.log:2: .*{what}"):
        read_carmen(p)


def test_missing_and_binary_files(tmp_path):
    with pytest.raises(LogFormatError, match="not found"):
        read_carmen(tmp_path / "nope.log")
    p = tmp_path / "bin.log"
    p.write_bytes(b"ODOM 0 0 0 0 0 0 1 h 1\n\xff\xfe\x00\x81")
    with pytest.raises(LogFormatError, match="not a text CARMEN log"):
        read_carmen(p)


def test_write_read_round_trip(intel_sample, tmp_path):
    log = read_carmen(intel_sample / "intel_sample.gfs.log")
    extra = LaserRecord("RLASER", np.array([1.5, np.nan], np.float32), -math.pi / 2, math.pi / 180, float("nan"),
                        np.array([1.0, 2.0, 0.5]), np.array([1.0, 2.0, 0.5]), 40.0, 40.0, "h", 0)
    p = write_carmen(tmp_path / "rt.log", log.lasers + [extra], log.odom)
    back = read_carmen(p)
    assert len(back.laser("FLASER")) == 30 and len(back.odom) == len(log.odom)
    a, b = log.laser_arrays(), back.laser_arrays()
    np.testing.assert_array_equal(np.sort(a["stamps"]), np.sort(b["stamps"]))
    order_a, order_b = np.argsort(a["stamps"], kind="stable"), np.argsort(b["stamps"], kind="stable")
    np.testing.assert_allclose(a["ranges"][order_a], b["ranges"][order_b], rtol=1e-6)
    np.testing.assert_allclose(a["laser_poses"][order_a], b["laser_poses"][order_b], rtol=1e-5)
    r = back.laser("RLASER")[0]
    assert r.ranges[0] == 1.5 and np.isnan(r.ranges[1])
