import numpy as np
import pytest

from hybridloc import geometry as G
from hybridloc.errors import InputError


def test_wrap_angle_range_and_edges():
    assert G.wrap_angle(np.pi) == pytest.approx(np.pi)
    assert G.wrap_angle(-np.pi) == pytest.approx(np.pi)  # (-pi, pi]: -pi maps to +pi
    assert G.wrap_angle(3 * np.pi) == pytest.approx(np.pi)
    assert G.wrap_angle(2 * np.pi + 0.1) == pytest.approx(0.1)
    a = np.linspace(-20, 20, 4001)
    w = G.wrap_angle(a)
    assert np.all(w > -np.pi) and np.all(w <= np.pi)
    np.testing.assert_allclose(np.cos(w), np.cos(a), atol=1e-12)
    assert np.isnan(G.wrap_angle(np.nan))


def test_angle_diff_shortest_way():
    assert G.angle_diff(np.deg2rad(179), np.deg2rad(-179)) == pytest.approx(np.deg2rad(-2))
    assert G.angle_diff(0.3, 0.1) == pytest.approx(0.2)


def test_compose_hand_value():
    a = np.array([1.0, 2.0, np.pi / 2])
    b = np.array([1.0, 0.0, np.pi / 2])
    # moving 1 m forward while facing +y ends at (1, 3), facing -x
    np.testing.assert_allclose(G.compose(a, b), [1.0, 3.0, np.pi], atol=1e-12)


def test_inverse_and_relative_identities(rng):
    a = np.column_stack([rng.normal(size=(50, 2)) * 10, rng.uniform(-np.pi, np.pi, 50)])
    b = np.column_stack([rng.normal(size=(50, 2)) * 10, rng.uniform(-np.pi, np.pi, 50)])
    np.testing.assert_allclose(G.compose(a, G.inverse(a)), np.zeros((50, 3)), atol=1e-9)
    np.testing.assert_allclose(G.compose(a, G.relative(a, b)), b, atol=1e-9)
    # broadcasting a single pose against a stack
    np.testing.assert_allclose(G.compose(a[0], b)[3], G.compose(a[0], b[3]), atol=1e-12)


def test_transform_points_shapes_and_values():
    pose = np.array([1.0, 1.0, np.pi / 2])
    pts = np.array([[1.0, 0.0], [0.0, 2.0]])
    np.testing.assert_allclose(G.transform_points(pose, pts), [[1.0, 2.0], [-1.0, 1.0]], atol=1e-12)
    out = G.transform_points(np.stack([pose, np.zeros(3)]), pts)
    assert out.shape == (2, 2, 2)
    np.testing.assert_allclose(out[1], pts)


def test_circular_mean_across_pi():
    t = np.deg2rad([170.0, -170.0])
    assert abs(G.circular_mean(t)) == pytest.approx(np.pi)
    assert G.circular_mean(np.array([0.1, 0.3]), weights=np.array([1.0, 3.0])) == pytest.approx(
        np.arctan2(np.sin(0.1) + 3 * np.sin(0.3), np.cos(0.1) + 3 * np.cos(0.3)))
    assert np.isnan(G.circular_mean(np.array([0.0, np.pi])))


def test_bad_shapes_raise_input_error():
    with pytest.raises(InputError, match="shape"):
        G.compose(np.zeros(2), np.zeros(3))
    with pytest.raises(InputError, match="points"):
        G.transform_points(np.zeros(3), np.zeros((4, 3)))


def test_pose_lerp_hand_values_and_the_short_arc():
    a = np.array([[0.0, 0.0, 3.0], [1.0, 2.0, 0.0]])
    b = np.array([[2.0, -2.0, -3.0], [1.0, 2.0, 1.0]])
    out = G.pose_lerp(a, b, [0.5, 0.25])
    # 3.0 -> -3.0 the short way crosses pi (2 pi - 6 rad = 0.283 rad), not 0
    np.testing.assert_allclose(out, [[1.0, -1.0, np.pi], [1.0, 2.0, 0.25]], atol=1e-12)
    np.testing.assert_array_equal(G.pose_lerp(a, b, [0.0, 0.0]), a)


def test_poses_at_interpolates_holds_the_ends_and_hits_stamps_exactly():
    t = np.array([0.0, 1.0, 3.0])
    p = np.array([[0.0, 0.0, 3.0], [1.0, 0.0, -3.0], [1.0, 2.0, -3.0]])
    out = G.poses_at(t, p, [-1.0, 0.5, 2.0, 5.0])
    np.testing.assert_allclose(out, [[0, 0, 3.0], [0.5, 0, np.pi], [1.0, 1.0, -3.0], [1.0, 2.0, -3.0]])
    q = G.poses_at(t, p * [0.1, 0.3, 1.0], t)  # on a stamp: that pose, bit for bit
    np.testing.assert_array_equal(q, p * [0.1, 0.3, 1.0])
    np.testing.assert_array_equal(G.poses_at([2.0], p[:1], [0.0, 9.0]), p[[0, 0]])
    with pytest.raises(InputError, match="sorted"):
        G.poses_at(t[::-1], p, [0.5])
    with pytest.raises(InputError, match="non-empty"):
        G.poses_at([], np.zeros((0, 3)), [0.5])


def test_yaw_from_quaternion_hand_values():
    assert G.yaw_from_quaternion(0.0, 0.0, 0.0, 1.0) == 0.0  # identity
    assert G.yaw_from_quaternion(0.0, 0.0, 1.0, 0.0) == np.pi  # half turn about z
    assert G.yaw_from_quaternion(0.0, 0.0, -1.0, 0.0) == np.pi  # the other half turn: (-pi, pi] gives +pi
    s = np.sqrt(0.5)
    assert G.yaw_from_quaternion(0.0, 0.0, s, s) == pytest.approx(np.pi / 2)
    assert G.yaw_from_quaternion(0.0, 0.0, -s, s) == pytest.approx(-np.pi / 2)
    assert G.yaw_from_quaternion(0.0, 0.0, -0.3, -0.3) == pytest.approx(np.pi / 2)  # q and -q: the same rotation
    # not normalized: the yaw of the normalized quaternion
    assert G.yaw_from_quaternion(0, 0, 2 * np.sin(0.25), 2 * np.cos(0.25)) == pytest.approx(0.5)
    # a pure roll of 90 deg about x has no yaw
    assert G.yaw_from_quaternion(s, 0.0, 0.0, s) == pytest.approx(0.0)
    # arrays broadcast
    np.testing.assert_allclose(G.yaw_from_quaternion(0.0, 0.0, [0.0, s], [1.0, s]), [0.0, np.pi / 2])


def test_quaternion_from_yaw_hand_values_and_round_trip():
    np.testing.assert_array_equal(G.quaternion_from_yaw(0.0), [0.0, 0.0, 0.0, 1.0])
    np.testing.assert_allclose(G.quaternion_from_yaw(np.pi), [0.0, 0.0, 1.0, 0.0], atol=1e-16)
    np.testing.assert_allclose(G.quaternion_from_yaw(-np.pi), [0.0, 0.0, -1.0, 0.0], atol=1e-16)
    np.testing.assert_allclose(G.quaternion_from_yaw(np.pi / 2), [0.0, 0.0, np.sqrt(0.5), np.sqrt(0.5)])
    yaw = np.array([-np.pi + 1e-9, -1.0, 0.0, 0.5, np.pi])
    q = G.quaternion_from_yaw(yaw)
    assert q.shape == (5, 4)
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0)
    np.testing.assert_allclose(G.yaw_from_quaternion(*q.T), yaw, atol=1e-9)
    assert G.yaw_from_quaternion(*G.quaternion_from_yaw(-np.pi)) == np.pi  # -pi comes back as +pi
