"""The replay result as a ROS 2 bag: nav2's covariance layout, map -> odom, the particle clouds; read back."""

import math

import numpy as np
import pytest

from hybridloc.errors import LogFormatError
from hybridloc.formats.resultbag import nav2_covariance, write_result_bag
from hybridloc.geometry import compose, inverse


def test_nav2_covariance_layout():
    c = np.array([[1.0, 2.0, 3.0], [2.0, 4.0, 5.0], [3.0, 5.0, 6.0]])
    v = nav2_covariance(c).reshape(6, 6)
    assert v[0, 0] == 1 and v[0, 1] == 2 and v[0, 5] == 3 and v[1, 1] == 4 and v[1, 5] == 5 and v[5, 5] == 6
    assert v[5, 0] == 3 and np.count_nonzero(v) == 9


def test_result_bag_reads_back(tmp_path):
    from rosbags.highlevel import AnyReader

    t = 100.0 + 0.25 * np.arange(8)
    poses = np.column_stack([np.linspace(0, 2, 8), np.zeros(8), np.linspace(0, math.pi / 2, 8)])
    odom = poses + [1.0, -1.0, 0.1]
    covs = np.tile(np.diag([0.01, 0.02, 0.003]), (8, 1, 1))
    clouds = [np.repeat(p[None], 5, 0) for p in poses]
    path = write_result_bag(tmp_path / "res", t, poses, covs, odom, clouds, cloud_every_s=0.5)
    with AnyReader([path]) as r:
        counts = {c.topic: c.msgcount for c in r.connections}
        assert counts == {"/amcl_pose": 8, "/tf": 8, "/particle_cloud": 4}  # a cloud every 0.5 s
        msgs = {c.topic: [] for c in r.connections}
        for c, ts, raw in r.messages():
            msgs[c.topic].append((ts, r.deserialize(raw, c.msgtype)))
    ts, m = msgs["/amcl_pose"][3]
    assert ts == int(round(t[3] * 1e9)) and m.header.frame_id == "map"
    assert m.pose.pose.position.x == pytest.approx(poses[3, 0])
    assert m.pose.covariance[0] == pytest.approx(0.01) and m.pose.covariance[35] == pytest.approx(0.003)
    tf = msgs["/tf"][3][1].transforms[0]
    assert (tf.header.frame_id, tf.child_frame_id) == ("map", "odom")
    want = compose(poses[3], inverse(odom[3]))
    assert tf.transform.translation.x == pytest.approx(want[0]) and tf.transform.translation.y == pytest.approx(want[1])
    assert len(msgs["/particle_cloud"][0][1].poses) == 5
    with pytest.raises(LogFormatError, match="exists"):
        write_result_bag(path, t, poses, covs, odom)
