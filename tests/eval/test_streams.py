import numpy as np
import pytest

from hybridloc.eval.streams import kidnap_stream, splice
from hybridloc.formats import SequenceWriter, read_sequence
from hybridloc.geometry import relative
from hybridloc.sensors import LidarSpec

LIDAR8 = LidarSpec(num_beams=8)


def _write(path, start, heading, n=40):
    with SequenceWriter(path, LIDAR8, None, None) as w:
        for k in range(n):
            gt = np.array([start[0] + 0.1 * k * np.cos(heading), start[1] + 0.1 * k * np.sin(heading), heading])
            odom = np.array([0.1 * k, 0.0, 0.0])  # odometry frame: straight along x
            w.append(k / 8.0, np.full(8, 2.0, np.float32), odom, gt=gt)
    return read_sequence(path)


def test_splice_reports_no_motion_across_kidnap(tmp_path):
    a = _write(tmp_path / "a", (0, 0), 0.0)
    b = _write(tmp_path / "b", (10, 5), np.pi / 2)
    s = splice([a, b], [(0, 5, 20), (1, 10, 30)])
    assert len(s) == 35 and s.kidnap_steps == [15]
    k = s.kidnap_steps[0]
    np.testing.assert_allclose(s.odom[k], s.odom[k - 1])  # teleport: odometry says nothing
    np.testing.assert_allclose(relative(s.odom[k], s.odom[k + 1]), [0.1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(s.gt[k], b.gt[10])
    assert np.all(np.diff(s.t) > 0)
    img, scan, odom, gt, t = s.frame(k)
    assert img is None and scan.num_beams == 8
    assert scan.stamp == t == s.t[k]  # restamped: the recorded stamp (10 / 8 s) would go back in time
    np.testing.assert_allclose(gt, b.gt[10])


def test_kidnap_stream_is_seeded_and_jumps_far(tmp_path):
    a = _write(tmp_path / "a", (0, 0), 0.0, n=200)
    b = _write(tmp_path / "b", (30, 30), 0.0, n=200)
    s1 = kidnap_stream([a, b], 4, np.random.default_rng(5), segment_s=3.0, min_jump_m=3.0)
    s2 = kidnap_stream([a, b], 4, np.random.default_rng(5), segment_s=3.0, min_jump_m=3.0)
    np.testing.assert_array_equal(s1.refs, s2.refs)
    assert len(s1.kidnap_steps) == 4
    for k in s1.kidnap_steps:
        assert np.hypot(*(s1.gt[k, :2] - s1.gt[k - 1, :2])) >= 3.0 - 0.1


def test_splice_refuses_bad_segment(tmp_path):
    from hybridloc.errors import ConfigError

    a = _write(tmp_path / "a", (0, 0), 0.0)
    with pytest.raises(ConfigError, match="outside"):
        splice([a], [(0, 30, 50)])
