"""A* on the planning grid held to its plain-Python reference; the planner's paths stay in free space."""

from __future__ import annotations

import numpy as np

from hybridloc.sim.planner import Planner, astar, astar_reference
from hybridloc.sim.worlds import load_world


def test_astar_equals_reference_on_random_grids():
    rng = np.random.default_rng(11)
    found = 0
    for _ in range(60):
        h, w = (int(v) for v in rng.integers(1, 40, 2))
        free = rng.random((h, w)) > rng.uniform(0.0, 0.45)
        sx, gx = (int(v) for v in rng.integers(0, w, 2))
        sy, gy = (int(v) for v in rng.integers(0, h, 2))
        free[sy, sx] = free[gy, gx] = True
        got, ref = astar(free, sx, sy, gx, gy), astar_reference(free, sx, sy, gx, gy)
        np.testing.assert_array_equal(got, ref)
        found += len(got) > 0
        if len(got):
            assert tuple(got[0]) == (sx, sy) and tuple(got[-1]) == (gx, gy) and free[got[:, 1], got[:, 0]].all()
            assert np.abs(np.diff(got, axis=0)).max(initial=0) <= 1
    assert 10 < found < 60  # reachable and unreachable goals both occur


def test_astar_hand_cases():
    free = np.ones((3, 4), bool)
    np.testing.assert_array_equal(astar(free, 1, 1, 1, 1), [[1, 1]])  # start is the goal
    np.testing.assert_array_equal(astar(free, 0, 0, 3, 0), [[0, 0], [1, 0], [2, 0], [3, 0]])
    free[:, 2] = False  # a wall across the grid
    assert astar(free, 0, 0, 3, 0).shape == (0, 2) and astar_reference(free, 0, 0, 3, 0).shape == (0, 2)
    corner = np.array([[True, False], [False, True]])  # only a diagonal step, which would cut a corner
    assert astar(corner, 0, 0, 1, 1).shape == (0, 2)


def test_planned_paths_stay_in_free_space():
    planner = Planner(load_world("office").grid, 0.4, 0.1)
    rng = np.random.default_rng(2)
    for _ in range(5):
        path = planner.plan(planner.random_point(rng), planner.random_point(rng))
        assert path is not None and all(planner.line_free(a, b) for a, b in zip(path[:-1], path[1:]))
