"""Trajectories: collision-free, serving-robot speeds, 8 Hz stamps, the four patterns look like themselves."""

from __future__ import annotations

import numpy as np
import pytest

from hybridloc.errors import ConfigError
from hybridloc.geometry import angle_diff
from hybridloc.sim.planner import Planner
from hybridloc.sim.trajectories import PATTERNS, TrajectoryParams, generate_trajectory
from hybridloc.sim.worlds import load_world


@pytest.fixture(scope="module")
def office():
    w = load_world("office")
    return w, Planner(w.grid, 0.4)


_PLANNERS: dict = {}


def _planner(name):
    if name not in _PLANNERS:
        w = load_world(name)
        _PLANNERS[name] = (w, Planner(w.grid, 0.4))
    return _PLANNERS[name]


@pytest.mark.parametrize("world", ["office", "restaurant", "hotel"])
@pytest.mark.parametrize("pattern", PATTERNS)
def test_patterns_are_collision_free_and_timed(world, pattern):
    w, pl = _planner(world)
    p = TrajectoryParams()
    times, poses = generate_trajectory(pl, pattern, 600, p, np.random.default_rng(11))
    assert poses.shape == (600, 3) and times.shape == (600,)
    np.testing.assert_allclose(np.diff(times), 1 / 8)
    assert w.grid.distance_at(poses[:, :2]).min() >= 0.3  # robot radius 0.25 m + margin
    assert np.all(np.abs(poses[:, 2]) <= np.pi)
    v = np.hypot(*np.diff(poses[:, :2], axis=0).T) * 8
    assert v.max() <= p.speed_max_mps + 1e-6
    w_rate = np.abs(angle_diff(poses[1:, 2], poses[:-1, 2])) * 8
    assert w_rate.max() <= p.omega_max_radps + 1e-6
    moving = v > 0.05
    # the robot drives forward (heading along the motion)
    d = np.diff(poses[:, :2], axis=0)[moving]
    head = np.arctan2(d[:, 1], d[:, 0])
    assert np.median(np.abs(angle_diff(head, poses[:-1, 2][moving]))) < 0.1
    assert v.mean() > 0.1


def test_pattern_character(office):
    _, pl = office
    rng = lambda: np.random.default_rng(5)  # noqa: E731
    _, rot = generate_trajectory(pl, "rotations", 1200, TrajectoryParams(), rng())
    v = np.hypot(*np.diff(rot[:, :2], axis=0).T) * 8
    turn = np.abs(angle_diff(rot[1:, 2], rot[:-1, 2]))
    # at least one full in-place turn: > 2 pi of heading change while (almost) not translating
    assert turn[v < 0.02].sum() > 2 * np.pi
    _, bf = generate_trajectory(pl, "back_and_forth", 800, TrajectoryParams(), rng())
    start = bf[0, :2]
    # back and forth: the robot comes back near its start several times
    near = np.hypot(*(bf[:, :2] - start).T) < 0.3
    assert np.count_nonzero(np.diff(near.astype(int)) == 1) >= 2
    _, zz = generate_trajectory(pl, "zigzag", 800, TrajectoryParams(), rng())
    # zigzag: heading changes sign repeatedly
    dth = angle_diff(zz[1:, 2], zz[:-1, 2])
    s = np.sign(dth[np.abs(dth) > 0.02])
    assert np.count_nonzero(np.diff(s) != 0) >= 4


def test_same_seed_same_trajectory(office):
    _, pl = office
    a = generate_trajectory(pl, "loop", 300, TrajectoryParams(), np.random.default_rng(2))[1]
    b = generate_trajectory(pl, "loop", 300, TrajectoryParams(), np.random.default_rng(2))[1]
    c = generate_trajectory(pl, "loop", 300, TrajectoryParams(), np.random.default_rng(3))[1]
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)


def test_astar_path_on_free_cells(office):
    w, pl = office
    a, b = pl.random_point(np.random.default_rng(0)), pl.random_point(np.random.default_rng(1))
    path = pl.plan(a, b)
    assert path is not None
    for p, q in zip(path[:-1], path[1:]):
        assert pl.line_free(p, q)
    np.testing.assert_allclose(path[0], pl.snap(a))
    np.testing.assert_allclose(path[-1], pl.snap(b))


def test_bad_arguments(office):
    _, pl = office
    with pytest.raises(ConfigError, match="pattern"):
        generate_trajectory(pl, "spiral", 10, TrajectoryParams(), np.random.default_rng(0))
    with pytest.raises(ConfigError, match="speed"):
        TrajectoryParams(speed_min_mps=0.9, speed_max_mps=0.8)
