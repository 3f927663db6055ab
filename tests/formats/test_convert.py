"""Log -> sequence conversion: bags (ROS 1 and 2, images, odometry at scan stamps) and CARMEN logs."""

import math

import numpy as np
import pytest

from hybridloc.errors import LogFormatError
from hybridloc.formats.carmen import read_carmen
from hybridloc.formats.convert import (
    LogFrames,
    bag_frames,
    carmen_frames,
    existing_log,
    import_log,
    is_bag,
    write_frames,
)
from hybridloc.formats.rosbag import write_bag
from hybridloc.formats.sequence import read_sequence
from hybridloc.sensors import LidarSpec


@pytest.mark.parametrize("ros_version", [1, 2])
def test_bag_imports_into_the_same_sequence(tmp_path, rng, bag_data, ros_version):
    data = bag_data(rng)
    bag = write_bag(tmp_path / ("b.bag" if ros_version == 1 else "b2"), data, ros_version=ros_version)
    seq = import_log(bag, tmp_path / "seq")
    again = read_sequence(tmp_path / "seq")
    assert len(seq) == len(again) == 12
    np.testing.assert_allclose(again.times, data.scan_stamps, atol=1e-9)
    np.testing.assert_array_equal(np.asarray(again.ranges), data.ranges)
    np.testing.assert_allclose(again.odom, data.odom_poses, atol=1e-9)
    np.testing.assert_array_equal(np.asarray(again.images), data.images)
    assert again.gt is None and again.camera.width_px == 8 and again.camera.height_px == 6
    assert again.lidar.angle_min_rad == pytest.approx(-1.0) and again.lidar.range_max_m == pytest.approx(10.0)
    assert again.meta == {"source": "real", "bag": str(bag), "dropped_scans_without_image": 0}
    f = again[1]
    assert np.isnan(f.scan.ranges[4]) and not f.scan.valid[4]


def test_odometry_is_interpolated_at_the_scan_stamps(tmp_path, rng, bag_data):
    data = bag_data(rng, n=6, with_images=False)
    # odometry at half the rate and shifted: scans at 1000.0, 1000.1, ...; odom x = 0, 1, 2 at
    # 1000.05, 1000.25, 1000.45 -> x(1000.1) = 0.25; held at the ends
    data.odom_stamps = data.scan_stamps[::2] + 0.05
    data.odom_poses = np.column_stack([np.arange(3.0), np.zeros(3), np.zeros(3)])
    frames = bag_frames(write_bag(tmp_path / "o.bag", data))
    np.testing.assert_allclose(frames.odom[:, 0], [0.0, 0.25, 0.75, 1.25, 1.75, 2.0], atol=1e-6)
    assert frames.images is None and frames.camera is None and frames.gt is None


def test_scans_take_the_nearest_image_and_drop_those_without_one(tmp_path, rng, bag_data):
    data = bag_data(rng, n=6)
    # images 0.02 s after scans 0..3 only: scans 4 and 5 are 0.08 s and 0.18 s from the last image
    data.image_stamps = data.scan_stamps[:4] + 0.02
    data.images = data.images[:4]
    frames = bag_frames(write_bag(tmp_path / "i.bag", data), camera_hfov_rad=1.2)
    np.testing.assert_allclose(frames.times, data.scan_stamps[:4], atol=1e-9)
    np.testing.assert_array_equal(frames.images, data.images)
    assert frames.meta["dropped_scans_without_image"] == 2
    assert frames.camera.hfov_rad == 1.2 and frames.camera.shape == (6, 8, 3)
    with pytest.raises(LogFormatError, match="no image within 0.01 s"):
        bag_frames(tmp_path / "i.bag", image_tolerance_s=0.01)


def test_carmen_corrected_log_gives_ground_truth(intel_sample, tmp_path):
    log = intel_sample / "intel_sample.gfs.log"
    seq = import_log(log, tmp_path / "gfs", corrected=True)
    arr = read_carmen(log).laser_arrays()
    order = np.argsort(arr["stamps"], kind="stable")
    assert len(seq) == 30 and np.all(np.diff(seq.times) >= 0)
    np.testing.assert_array_equal(seq.times, arr["stamps"][order])
    np.testing.assert_array_equal(seq.gt, arr["laser_poses"][order])
    np.testing.assert_array_equal(seq.odom, arr["robot_poses"][order])
    assert seq.lidar.angle_increment_rad == pytest.approx(math.pi / 180)
    assert seq.meta == {"source": "real", "carmen_log": str(log), "laser_kind": "FLASER", "corrected": True,
                        "skipped_lines": 0}
    plain = carmen_frames(log, angle_increment_rad=0.02)
    assert plain.gt is None and plain.lidar.angle_increment_rad == 0.02


def test_carmen_errors_name_the_file_and_leave_nothing(tmp_path):
    bad = tmp_path / "bad.log"
    bad.write_text("FLASER 2 1.0\n")
    with pytest.raises(LogFormatError, match="bad.log:1: malformed FLASER"):
        import_log(bad, tmp_path / "x")
    assert not (tmp_path / "x").exists()
    with pytest.raises(LogFormatError, match="no FLASER lines"):
        carmen_frames(bad, strict=False)  # the one line is skipped: nothing left
    raw = tmp_path / "raw.log"
    raw.write_text("RAWLASER2 0 -0.5 1.0 0.25 8.0 0.01 0 4 1 1 1 1 0 104.0 host 4.0\n")
    with pytest.raises(LogFormatError, match="carry no robot pose"):
        carmen_frames(raw, laser_kind="RAWLASER2")
    with pytest.raises(LogFormatError, match="nope.log: log or bag not found"):
        import_log(tmp_path / "nope.log", tmp_path / "y")


def test_is_bag_and_existing_log(intel_sample, tmp_path, rng, bag_data):
    assert is_bag(intel_sample / "intel_sample.bag")
    assert not is_bag(intel_sample / "intel_sample.gfs.log")
    ros2 = write_bag(tmp_path / "r2", bag_data(rng, 2, with_images=False), ros_version=2)
    assert ros2.is_dir() and is_bag(ros2)
    assert not is_bag(tmp_path)  # a folder without metadata.yaml
    magic = tmp_path / "no_suffix"
    magic.write_bytes((intel_sample / "intel_sample.bag").read_bytes()[:100])
    assert is_bag(magic)
    assert is_bag(tmp_path / "missing.bag") and not is_bag(tmp_path / "missing.log")
    assert existing_log(str(magic)) == magic
    with pytest.raises(LogFormatError, match="missing.bag: log or bag not found"):
        existing_log(tmp_path / "missing.bag")


def test_write_frames_round_trip(tmp_path, rng):
    lidar = LidarSpec(num_beams=4, angle_min_rad=-1.0, angle_increment_rad=0.5, range_max_m=8.0)
    f = LogFrames(times=np.array([0.0, 0.5, 0.5]), ranges=rng.uniform(0, 8, (3, 4)).astype(np.float32),
                  odom=rng.normal(size=(3, 3)), gt=rng.normal(size=(3, 3)), lidar=lidar, meta={"k": [1, 2]})
    seq = write_frames(tmp_path / "s", f)
    np.testing.assert_array_equal(seq.times, f.times)
    np.testing.assert_array_equal(seq.ranges, f.ranges)
    np.testing.assert_array_equal(seq.odom, f.odom)
    np.testing.assert_array_equal(seq.gt, f.gt)
    assert seq.images is None and seq.lidar == lidar and seq.meta == {"k": [1, 2]} and seq.map_path is None
