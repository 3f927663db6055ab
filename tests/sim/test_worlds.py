"""Worlds: committed maps match the generator, sizes as specified, any map_server map works."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hybridloc.errors import ConfigError, MapError
from hybridloc.sim.planner import Planner
from hybridloc.sim.world import Appearance
from hybridloc.sim.worlds import BUILTIN_WORLDS, generate_world, load_world, maps_dir, save_world

MAPS = maps_dir()


@pytest.mark.parametrize("name", BUILTIN_WORLDS)
def test_committed_maps_match_the_generator(name):
    committed = load_world(name)
    assert committed.map_yaml == (MAPS / f"{name}.yaml").resolve()
    fresh = generate_world(name, 0)
    np.testing.assert_array_equal(committed.grid.data, fresh.grid.data)
    np.testing.assert_array_equal(committed.ids, fresh.ids)
    assert (MAPS / f"{name}.pgm").stat().st_size < 1_100_000
    # every occupied cell belongs to an element, free cells to none
    assert (committed.ids[committed.grid.occupied_mask] > 0).all()
    assert (committed.ids[committed.grid.free_mask] == 0).all()


def test_world_sizes_and_reachable_space():
    sizes = {n: load_world(n).grid.size_m for n in BUILTIN_WORLDS}
    assert sizes["restaurant"] == pytest.approx((26.0, 19.0))  # 25 x 18 m hall + 0.5 m margin
    assert sizes["office"] == pytest.approx((41.0, 31.0))
    assert sizes["hotel"][0] >= 64.0
    for n in BUILTIN_WORLDS:
        pl = Planner(load_world(n).grid, 0.4)
        assert pl.area_m2 > {"restaurant": 200, "office": 500, "hotel": 150}[n]


def test_hotel_rooms_are_near_identical():
    w = load_world("hotel")
    beds = sorted([e for e in w.appearance.elements if e.kind == "bed"], key=lambda e: (e.geom[1], e.geom[0]))
    assert len(beds) == 32
    south = [e for e in beds if e.geom[1] < 3]
    dx = np.diff([e.geom[0] for e in south])
    assert np.all(np.abs(dx - 4.0) < 0.07)  # 4 m room pitch, a few cm jitter


def test_generation_is_deterministic_and_seeded():
    a, b, c = generate_world("office", 0), generate_world("office", 0), generate_world("office", 1)
    np.testing.assert_array_equal(a.grid.data, b.grid.data)
    assert a.appearance.to_yaml() == b.appearance.to_yaml()
    assert not np.array_equal(a.grid.data, c.grid.data)


def test_any_map_server_map_gets_an_appearance(tmp_path):
    w = load_world(str(MAPS / "lab_small.yaml"), seed=3)
    assert w.appearance.mode == "components"
    assert (w.ids[w.grid.occupied_mask] > 0).all()
    kinds = {e.kind for e in w.appearance.elements}
    assert kinds == {"wall", "obstacle"}
    # seeded: same seed same look, other seed other look
    assert load_world(str(MAPS / "lab_small.yaml"), seed=3).appearance.to_yaml() == w.appearance.to_yaml()
    assert load_world(str(MAPS / "lab_small.yaml"), seed=4).appearance.to_yaml() != w.appearance.to_yaml()
    # saved with its appearance and loaded back: the same ids
    y = save_world(w, tmp_path / "lab.yaml")
    w2 = load_world(str(y))
    np.testing.assert_array_equal(w2.ids, w.ids)
    assert isinstance(Appearance.from_yaml(tmp_path / "lab.appearance.yaml"), Appearance)


def test_bad_world_arguments(tmp_path):
    with pytest.raises(ConfigError, match="unknown world 'moon'"):
        load_world("moon")
    with pytest.raises(MapError, match="not found"):
        load_world(str(tmp_path / "missing.yaml"))
    (tmp_path / "bad.appearance.yaml").write_text("version: 7\n")
    w = generate_world("restaurant")
    w.grid.save(tmp_path / "bad.yaml")
    with pytest.raises(MapError, match="appearance"):
        load_world(str(Path(tmp_path / "bad.yaml")))
