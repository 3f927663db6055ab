"""ROS bag reader/writer: the real Intel sample, ROS 1 and ROS 2 round trips, corrupt bags."""

import math

import numpy as np
import pytest

from hybridloc.errors import LogFormatError
from hybridloc.formats.rosbag import read_bag, write_bag


def test_reads_the_real_intel_sample(intel_sample):
    b = read_bag(intel_sample / "intel_sample.bag")
    assert b.topics == {"/tf": "tf2_msgs/msg/TFMessage", "/odom": "nav_msgs/msg/Odometry",
                        "/tf_static": "tf2_msgs/msg/TFMessage", "/scan": "sensor_msgs/msg/LaserScan"}
    assert b.ranges.shape == (635, 180) and b.ranges.dtype == np.float32
    assert b.lidar.num_beams == 180
    assert b.lidar.angle_min_rad == pytest.approx(-math.pi / 2)
    assert b.lidar.range_max_m == pytest.approx(80.0) and b.lidar.range_min_m == pytest.approx(0.1)
    assert b.scan_frame == "laser" and b.odom_frame == "odom" and b.odom_child_frame == "base_link"
    # first messages of intel.sort.bag: scan at 976052857.337530017, ranges 1.07 1.07 1.08 ...
    assert b.scan_stamps[0] == pytest.approx(976052857.337530017, abs=1e-6)
    assert b.ranges[0, :3].tolist() == pytest.approx([1.07, 1.07, 1.08])
    assert np.all(np.diff(b.scan_stamps) > 0) and np.all(np.diff(b.odom_stamps) >= 0)
    # first odometry: at the origin, yaw of quaternion (0, 0, -0.0012289997, 0.99999924)
    np.testing.assert_allclose(b.odom_poses[0], [0.0, 0.0, 2 * math.atan2(-0.0012289996906113586, 0.999999244779595)])
    # /tf carries the same odom -> base_link poses as /odom
    ts, poses = b.tf[("odom", "base_link")]
    np.testing.assert_allclose(poses, b.odom_poses)
    np.testing.assert_allclose(ts, b.odom_stamps)
    assert ("base_link", "laser") in b.tf_static and b.lidar.mount_pose == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("ros_version", [1, 2])
def test_bag_written_with_rosbags_reads_back(tmp_path, rng, bag_data, ros_version):
    data = bag_data(rng)
    bag = write_bag(tmp_path / ("b.bag" if ros_version == 1 else "b2"), data, ros_version=ros_version)
    back = read_bag(bag)
    np.testing.assert_allclose(back.scan_stamps, data.scan_stamps, atol=1e-9)
    np.testing.assert_array_equal(back.ranges, data.ranges)
    np.testing.assert_allclose(back.odom_poses, data.odom_poses, atol=1e-12)
    np.testing.assert_array_equal(back.images, data.images)
    assert back.lidar.num_beams == 16
    assert back.lidar.angle_increment_rad == pytest.approx(0.125)
    assert back.lidar.mount_pose == pytest.approx((0.2, 0.0, 0.1))


def test_compressed_images_read_back_within_jpeg_error(tmp_path, rng, bag_data):
    data = bag_data(rng, n=6)
    data.images = np.full((6, 16, 16, 3), 128, np.uint8)
    back = read_bag(write_bag(tmp_path / "c.bag", data, compressed_images=True))
    assert back.topics["/camera/image_raw/compressed"] == "sensor_msgs/msg/CompressedImage"
    assert back.images.shape == (6, 16, 16, 3) and np.abs(back.images.astype(int) - 128).max() <= 2  # JPEG


def test_corrupt_and_truncated_bags(intel_sample, tmp_path, rng):
    with pytest.raises(LogFormatError, match="bag not found"):
        read_bag(tmp_path / "none.bag")
    junk = tmp_path / "junk.bag"
    junk.write_bytes(b"#ROSBAG V2.0\n" + b"\x00" * 50)
    with pytest.raises(LogFormatError, match="junk.bag"):
        read_bag(junk)
    raw = (intel_sample / "intel_sample.bag").read_bytes()
    cut = tmp_path / "cut.bag"
    cut.write_bytes(raw[: len(raw) // 2])
    with pytest.raises(LogFormatError, match="cut.bag"):
        read_bag(cut)


def test_undecodable_message_names_topic_and_index(tmp_path, rng, bag_data):
    from rosbags.highlevel import AnyReader
    from rosbags.rosbag1 import Writer

    data = bag_data(rng, n=3, with_images=False)
    good = write_bag(tmp_path / "g.bag", data)
    bad = tmp_path / "bad.bag"
    with AnyReader([good]) as r, Writer(bad) as w:
        conns = {}
        k = 0
        for con, ts, rawmsg in r.messages():
            if con.topic not in conns:
                conns[con.topic] = w.add_connection(con.topic, con.msgtype, msgdef=con.msgdef.data, md5sum=con.digest)
            if con.topic == "/scan":
                k += 1
                if k == 2:
                    rawmsg = bytes(rawmsg)[:20]  # second scan message cut short
            w.write(conns[con.topic], ts, rawmsg)
    with pytest.raises(LogFormatError, match=r"bad.bag: topic /scan message 1: cannot be decoded"):
        read_bag(bad)


def test_topic_selection_errors(intel_sample):
    with pytest.raises(LogFormatError, match="no topic '/laser'"):
        read_bag(intel_sample / "intel_sample.bag", scan_topic="/laser")
    with pytest.raises(LogFormatError, match="topic '/odom' is nav_msgs/msg/Odometry"):
        read_bag(intel_sample / "intel_sample.bag", scan_topic="/odom")


def test_write_refuses_existing_path(tmp_path, rng, bag_data):
    p = tmp_path / "x.bag"
    p.write_text("")
    with pytest.raises(LogFormatError, match="exists"):
        write_bag(p, bag_data(rng, 2))
