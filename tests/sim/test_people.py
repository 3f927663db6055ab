"""People: walk through free space at walking speeds; the crowd is seeded."""

from __future__ import annotations

import numpy as np
import pytest

from hybridloc.errors import ConfigError
from hybridloc.sim.people import Crowd, PeopleParams
from hybridloc.sim.planner import Planner
from hybridloc.sim.worlds import load_world


def test_people_walk_in_free_space_at_walking_speed():
    w = load_world("restaurant")
    pl = Planner(w.grid, 0.25)
    times = np.arange(800) / 8.0
    crowd = Crowd(pl, times, PeopleParams(3, 3), np.random.default_rng(0))
    assert crowd.count == 3 and crowd.xy.shape == (800, 3, 2)
    d = w.grid.distance_at(crowd.xy.reshape(-1, 2))
    assert d.min() >= 0.2
    v = np.hypot(*np.diff(crowd.xy, axis=0).transpose(2, 0, 1)) * 8.0  # (F-1, P)
    assert v.max() <= 1.3 + 1e-6
    assert (v > 0.3).mean() > 0.4  # mostly walking, sometimes pausing
    xy, r, h, top, bot = crowd.at(10)
    assert xy.shape == (3, 2) and np.all((r >= 0.18) & (r <= 0.25)) and np.all((h >= 1.55) & (h <= 1.9))
    again = Crowd(pl, times, PeopleParams(3, 3), np.random.default_rng(0))
    np.testing.assert_array_equal(again.xy, crowd.xy)


def test_bad_people_params():
    with pytest.raises(ConfigError, match="count"):
        PeopleParams(count_min=3, count_max=1)
