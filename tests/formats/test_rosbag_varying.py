"""Bags whose LaserScan messages vary in beam count and start angle: read per message, written into a
version-2 sequence without losing beams or shifting angles; old (version-1) sequences read as before."""

import math

import numpy as np
import pytest

from hybridloc.errors import LogFormatError
from hybridloc.formats.convert import import_log
from hybridloc.formats.rosbag import BagData, read_bag, write_bag
from hybridloc.formats.sequence import FORMAT_VERSION, read_sequence, write_sequence
from hybridloc.sensors import LidarSpec

DEG = math.pi / 180


def _interlaced(n=8) -> BagData:
    """An interlaced SICK like the Freiburg clinic's: 181 beams from -90 deg, then 180 beams from
    -89.75, -89.5, -89.25 deg, 1 deg apart, repeating."""
    counts = np.array([181, 180, 180, 180] * (n // 4))
    a0 = np.array([-90.0, -89.75, -89.5, -89.25] * (n // 4)) * DEG
    rng = np.random.default_rng(3)
    ranges = np.full((n, 181), np.nan, np.float32)
    for k in range(n):
        ranges[k, : counts[k]] = rng.uniform(0.5, 20.0, counts[k]).astype(np.float32)
    ranges[1, 7] = np.nan  # a real no-return inside a short scan
    lidar = LidarSpec(num_beams=181, angle_min_rad=-90 * DEG, angle_increment_rad=DEG, range_min_m=0.1,
                      range_max_m=81.9, rate_hz=2.0)
    t = 50.0 + 0.5 * np.arange(n)
    odom = np.column_stack([0.1 * np.arange(n), np.zeros(n), np.zeros(n)])
    return BagData(lidar=lidar, scan_frame="laser", scan_stamps=t, ranges=ranges, scan_angle_min=a0,
                   scan_num_beams=counts, odom_frame="odom", odom_child_frame="base_link", odom_stamps=t.copy(),
                   odom_poses=odom)


def test_varying_scans_are_read_per_message(tmp_path):
    data = _interlaced()
    back = read_bag(write_bag(tmp_path / "v.bag", data))
    assert back.lidar.num_beams == 181 and back.lidar.angle_min_rad == pytest.approx(-90 * DEG)
    np.testing.assert_array_equal(back.scan_num_beams, data.scan_num_beams)
    np.testing.assert_allclose(back.scan_angle_min, data.scan_angle_min, atol=1e-7)  # float32 in the message
    np.testing.assert_array_equal(back.ranges, data.ranges)  # every beam, short scans padded with NaN
    assert np.isnan(back.ranges[1, 180]) and np.isfinite(back.ranges[0, 180])


def test_sequence_keeps_every_beam_at_its_own_angle(tmp_path):
    data = _interlaced()
    seq = import_log(write_bag(tmp_path / "v.bag", data), tmp_path / "seq")
    assert seq.header["version"] == 2 and seq.header["angle_min_per_frame"] is True
    assert seq.meta["beams_per_scan"] == [180, 181]
    np.testing.assert_array_equal(np.asarray(seq.ranges), data.ranges)
    seq.verify()
    for k in range(len(seq)):
        scan = seq[k].scan
        n = int(data.scan_num_beams[k])
        assert scan.angle_min == pytest.approx(data.scan_angle_min[k], abs=1e-7)
        # beam i of message k points at its own angle: angle_min_k + i deg, not the first scan's
        np.testing.assert_allclose(scan.angles[:n], data.scan_angle_min[k] + DEG * np.arange(n), atol=1e-6)
        assert scan.valid[n:].sum() == 0  # the padding is "no return"
    assert math.degrees(seq[1].scan.angles[0]) == pytest.approx(-89.75, abs=1e-5)


def test_constant_scans_still_write_a_version_1_sequence(tmp_path, rng, bag_data):
    seq = import_log(write_bag(tmp_path / "c.bag", bag_data(rng, with_images=False)), tmp_path / "seq")
    assert seq.header["version"] == FORMAT_VERSION == 1 and "angle_min_per_frame" not in seq.header
    assert seq.angle_min is None and (tmp_path / "seq" / "angle_min.npy").exists() is False
    assert seq[0].scan.angle_min == seq.lidar.angle_min_rad


def test_write_sequence_with_and_without_angles(tmp_path):
    lidar = LidarSpec(num_beams=4, angle_min_rad=-0.5, angle_increment_rad=0.25, range_min_m=0.1, range_max_m=5)
    t, r, o = np.arange(3.0), np.ones((3, 4)), np.zeros((3, 3))
    old = read_sequence(write_sequence(tmp_path / "old", lidar, None, None, t, r, o))
    assert old.header["version"] == 1 and old[2].scan.angle_min == -0.5
    new = read_sequence(write_sequence(tmp_path / "new", lidar, None, None, t, r, o, angle_min=[-0.5, -0.4, -0.3]))
    assert [new[i].scan.angle_min for i in range(3)] == [-0.5, -0.4, -0.3]


def test_a_varying_angle_increment_is_refused(tmp_path):
    from rosbags.rosbag1 import Writer
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS1_NOETIC)
    T = store.types
    path = tmp_path / "inc.bag"
    with Writer(path) as w:
        con = w.add_connection("/scan", "sensor_msgs/msg/LaserScan", typestore=store)
        for k, inc in enumerate((0.01, 0.02)):
            hdr = T["std_msgs/msg/Header"](seq=k, stamp=T["builtin_interfaces/msg/Time"](sec=10 + k, nanosec=0),
                                          frame_id="laser")
            m = T["sensor_msgs/msg/LaserScan"](header=hdr, angle_min=-1.0, angle_max=-1.0 + 2 * inc,
                                               angle_increment=inc, time_increment=0.0, scan_time=0.0,
                                               range_min=0.1, range_max=10.0,
                                               ranges=np.ones(3, np.float32), intensities=np.zeros(0, np.float32))
            w.write(con, (10 + k) * 10**9, store.serialize_ros1(m, m.__msgtype__))
    with pytest.raises(LogFormatError, match=r"inc\.bag: topic /scan message 1: angle_increment 0\.02.* differs"):
        read_bag(path)
