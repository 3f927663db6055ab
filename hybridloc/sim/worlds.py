"""Simulated worlds: the three built-in worlds, any map_server map as a world, loading and saving.

Three built-in worlds are generated procedurally from a seed at 0.05 m resolution and committed
to ``maps/`` (``<name>.yaml`` + ``.pgm`` + ``.appearance.yaml``):

* ``restaurant`` — a 25 × 18 m hall with tables, chairs, counters and pillars (like TheGardenParty);
* ``office`` — 40 × 30 m of rooms, corridors, an open-plan area and clutter (like ETRI);
* ``hotel`` — a 64 m corridor lined with 32 near-identical rooms and doors (like SusungHotel:
  single scans are geometrically ambiguous). Like a real hotel, each wing of four rooms is
  colour-coded and each wall section between two doors has its own picture, so the camera can tell
  places apart that the LiDAR cannot.

Their generators are in :mod:`hybridloc.sim.layouts` and :mod:`hybridloc.sim.hotel`; the world's
types (:class:`~hybridloc.sim.world.World`, elements, appearance file) in :mod:`hybridloc.sim.world`.
Any other map_server map becomes a world too: its occupied connected components become elements
whose look is drawn from a seed (:func:`appearance_for_grid`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hybridloc.errors import ConfigError, MapError
from hybridloc.grid import OccupancyGrid, load_map
from hybridloc.io_utils import atomic_write_text
from hybridloc.sim.builder import WALL_STYLES, WorldBuilder
from hybridloc.sim.hotel import hotel
from hybridloc.sim.layouts import office, restaurant
from hybridloc.sim.world import CEILING_M, TEXTURES, Appearance, World, grid_from_elements

__all__ = ["BUILTIN_WORLDS", "generate_world", "appearance_for_grid", "load_world", "save_world", "maps_dir"]

BUILTIN_WORLDS = ("restaurant", "office", "hotel")


def maps_dir() -> Path:
    """The shipped ``maps/`` folder (where the built-in worlds are committed; :mod:`hybridloc.resources`)."""
    from hybridloc.resources import resource_path

    return resource_path("maps")


_GENERATORS = {"restaurant": restaurant, "office": office, "hotel": hotel}


def generate_world(name: str, seed: int = 0) -> World:
    """Generate a built-in world from ``seed`` (deterministic). Raises ConfigError for unknown names."""
    if name not in _GENERATORS:
        raise ConfigError(f"world: unknown built-in world {name!r}; choose one of {list(BUILTIN_WORLDS)} "
                          f"or give a map_server YAML path")
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), 0x5EED, BUILTIN_WORLDS.index(name)]))
    w_m, h_m, interior, app = _GENERATORS[name](rng)
    app.seed = int(seed)
    grid = grid_from_elements(w_m, h_m, interior, app.elements, name)
    return World(name, grid, app, None)


def appearance_for_grid(grid: OccupancyGrid, seed: int = 0, name: str = "map") -> Appearance:
    """An appearance for any map: each 8-connected component of occupied cells becomes one element.

    Large components (> 2 m extent) are walls up to the ceiling; small ones obstacles of random height.
    """
    from scipy.ndimage import find_objects, label

    rng = np.random.default_rng(np.random.SeedSequence([int(seed), 0xA77]))
    lab, n = label(grid.occupied_mask, structure=np.ones((3, 3), int))
    b = WorldBuilder(rng)
    for k, sl in enumerate(find_objects(lab), start=1):
        if sl is None:
            continue
        ext = max(sl[0].stop - sl[0].start, sl[1].stop - sl[1].start) * grid.resolution
        if ext > 2.0:
            tex, ca, cb, sc = WALL_STYLES[int(rng.integers(len(WALL_STYLES)))]
            b.add("wall", "component", (k,), CEILING_M, tex, b.jitter(ca, 0.05), b.jitter(cb, 0.05),
                  sc * rng.uniform(0.8, 1.25))
        else:
            tex = TEXTURES[int(rng.choice([0, 1, 3, 5]))]
            b.add("obstacle", "component", (k,), rng.uniform(0.5, 1.8), tex, tuple(rng.uniform(0.15, 0.9, 3)),
                  tuple(rng.uniform(0.1, 0.7, 3)), rng.uniform(0.1, 0.6))
    fa = rng.uniform(0.3, 0.6, 3)
    return Appearance(name, int(seed), "components", b.els,
                      {"color_a": [round(float(v), 4) for v in fa],
                       "color_b": [round(float(v), 4) for v in fa * 0.9], "tile_m": 0.6},
                      {"color": [0.88, 0.88, 0.86], "height_m": CEILING_M, "light_color": [1.0, 1.0, 0.95],
                       "light_period_m": 2.4})


def save_world(world: World, yaml_path) -> Path:
    """Write ``<stem>.yaml`` + ``.pgm`` + ``.appearance.yaml`` beside each other (atomic writes)."""
    yaml_path = Path(yaml_path)
    grid = world.grid
    grid.image = f"{yaml_path.stem}.pgm"
    grid.save(yaml_path)
    atomic_write_text(yaml_path.with_name(f"{yaml_path.stem}.appearance.yaml"), world.appearance.to_yaml())
    world.map_yaml = yaml_path
    return yaml_path


def load_world(world: str | Path, seed: int = 0) -> World:
    """A built-in world name or a map_server YAML path -> World.

    Built-in names load ``maps/<name>.yaml`` (generated on the fly when the files are absent). For
    another map, ``<stem>.appearance.yaml`` beside it is used if present; otherwise an appearance
    is generated from ``seed``. Raises ConfigError / MapError with one clear line.
    """
    s = str(world)
    if s in BUILTIN_WORLDS:
        y = maps_dir() / f"{s}.yaml"
        if y.is_file():
            return _load(y, s, seed)
        return generate_world(s, seed)
    if not (s.endswith(".yaml") or s.endswith(".yml")):
        raise ConfigError(f"world: unknown world {s!r}; choose one of {list(BUILTIN_WORLDS)} or give a map_server "
                          f"YAML path")
    return _load(Path(s), Path(s).stem, seed)


def _load(y: Path, name: str, seed: int) -> World:
    grid = load_map(y)
    ap = y.with_name(f"{y.stem}.appearance.yaml")
    app = Appearance.from_yaml(ap) if ap.is_file() else appearance_for_grid(grid, seed, name)
    if not grid.free_mask.any():
        raise MapError(f"{y}: the map has no free cells; nothing to simulate in")
    return World(name, grid, app, y.resolve())


def main(argv=None) -> int:
    """Regenerate the built-in worlds into ``maps/``: ``python -m hybridloc.sim.worlds [--seed S]``."""
    import argparse

    ap = argparse.ArgumentParser(description=main.__doc__)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=str(maps_dir()))
    a = ap.parse_args(argv)
    for name in BUILTIN_WORLDS:
        w = generate_world(name, a.seed)
        y = save_world(w, Path(a.out) / f"{name}.yaml")
        info = w.grid.info()
        print(f"{y}: {info['width_m']:.1f} x {info['height_m']:.1f} m, {len(w.appearance.elements)} elements, "
              f"free {info['free_area_m2']:.0f} m2")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
