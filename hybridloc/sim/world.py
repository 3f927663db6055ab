"""A simulated world's data: the elements (walls, obstacles) and their look, and their rasterization.

A world is a list of :class:`Element` s (axis-aligned boxes and circles, each with a height and a
texture). The occupancy grid is their rasterization; the camera renderer uses an id raster
(which element occupies each cell) and the element table. The built-in worlds and loading are in
:mod:`hybridloc.sim.worlds`.

Appearance file (``<map stem>.appearance.yaml``)::

    version: 1
    world: hotel
    seed: 0
    mode: elements | components     # elements: listed shapes; components: connected components
    floor: {color_a: [r,g,b], color_b: [r,g,b], tile_m: 0.6}
    ceiling: {color: [r,g,b], height_m: 2.6, light_color: [r,g,b], light_period_m: 2.4}
    elements:
      - {id: 1, kind: wall, shape: box, geom: [x0, y0, x1, y1], height_m: 2.6, texture: wainscot,
         color_a: [r,g,b], color_b: [r,g,b], scale_m: 0.5, top: [r,g,b]}
      - {id: 2, kind: table, shape: circle, geom: [cx, cy, r], ...}
      - {id: 3, kind: obstacle, shape: component, geom: [label], ...}   # mode: components

Colours are floats in [0, 1].
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from hybridloc.errors import MapError
from hybridloc.grid import OccupancyGrid

__all__ = ["RES_M", "CEILING_M", "TEXTURES", "Element", "Appearance", "World", "grid_from_elements"]

RES_M = 0.05
CEILING_M = 2.6
TEXTURES = ("plain", "vstripes", "wainscot", "tiles", "panels", "wood", "door", "brick")


@dataclass
class Element:
    """One wall or obstacle.

    Attributes:
        id: element id (>= 1), its value in the id raster.
        kind: 'wall', 'table', 'chair', 'counter', 'pillar', 'cabinet', 'desk', 'bed', 'door', 'plant',
            'obstacle', ...
        shape: 'box' (geom = x0, y0, x1, y1 in m), 'circle' (geom = cx, cy, r) or 'component'
            (geom = [label] of a connected component of the occupied cells).
        height_m: height above the floor (m); >= the ceiling height means the camera cannot see over it.
        texture: one of TEXTURES.
        color_a, color_b: RGB in [0, 1]; scale_m: texture period (m); top: RGB of the top surface.
    """

    id: int
    kind: str
    shape: str
    geom: tuple
    height_m: float
    texture: str = "plain"
    color_a: tuple = (0.8, 0.8, 0.8)
    color_b: tuple = (0.5, 0.5, 0.5)
    scale_m: float = 0.5
    top: tuple = (0.6, 0.6, 0.6)

    def to_dict(self) -> dict:
        r = lambda v: [round(float(x), 4) for x in v]  # noqa: E731
        return {"id": int(self.id), "kind": self.kind, "shape": self.shape, "geom": [float(g) for g in self.geom],
                "height_m": round(float(self.height_m), 4), "texture": self.texture, "color_a": r(self.color_a),
                "color_b": r(self.color_b), "scale_m": round(float(self.scale_m), 4), "top": r(self.top)}


@dataclass
class Appearance:
    """The look of a world: elements plus floor and ceiling."""

    world: str
    seed: int
    mode: str = "elements"
    elements: list[Element] = field(default_factory=list)
    floor: dict = field(default_factory=lambda: {"color_a": [0.55, 0.45, 0.35], "color_b": [0.5, 0.4, 0.3],
                                                 "tile_m": 0.6})
    ceiling: dict = field(default_factory=lambda: {"color": [0.85, 0.85, 0.82], "height_m": CEILING_M,
                                                   "light_color": [1.0, 1.0, 0.95], "light_period_m": 2.4})

    def to_yaml(self) -> str:
        return yaml.safe_dump({"version": 1, "world": self.world, "seed": int(self.seed), "mode": self.mode,
                               "floor": self.floor, "ceiling": self.ceiling,
                               "elements": [e.to_dict() for e in self.elements]}, sort_keys=False)

    @classmethod
    def from_yaml(cls, path) -> Appearance:
        path = Path(path)
        try:
            d = yaml.safe_load(path.read_text())
        except (OSError, yaml.YAMLError, UnicodeDecodeError) as e:
            raise MapError(f"{path}: unreadable appearance file ({type(e).__name__})") from None
        if not isinstance(d, dict) or d.get("version") != 1:
            raise MapError(f"{path}: not an appearance file (version 1)")
        try:
            els = []
            for e in d.get("elements") or []:
                if e["texture"] not in TEXTURES:
                    raise MapError(f"{path}: element {e['id']}: unknown texture {e['texture']!r}")
                els.append(Element(int(e["id"]), str(e["kind"]), str(e["shape"]), tuple(e["geom"]),
                                   float(e["height_m"]), e["texture"], tuple(e["color_a"]), tuple(e["color_b"]),
                                   float(e["scale_m"]), tuple(e["top"])))
            return cls(str(d.get("world", path.stem)), int(d.get("seed", 0)), str(d.get("mode", "elements")), els,
                       dict(d["floor"]), dict(d["ceiling"]))
        except (KeyError, TypeError, ValueError) as e:
            raise MapError(f"{path}: malformed appearance field ({e})") from None


@dataclass
class World:
    """A grid plus its appearance; ``ids`` is the (H, W) int32 element id of each cell (0 = none).

    ``tables()`` gives the per-element arrays the renderer uses.
    """

    name: str
    grid: OccupancyGrid
    appearance: Appearance
    map_yaml: Path | None = None
    _ids: np.ndarray | None = field(default=None, repr=False)

    @property
    def ids(self) -> np.ndarray:
        if self._ids is None:
            self._ids = _id_raster(self.grid, self.appearance)
        return self._ids

    def tables(self) -> dict:
        """Element tables indexed by id (row 0 unused): heights, texture codes, colours, anchors."""
        els = self.appearance.elements
        n = 1 + max([e.id for e in els], default=0)
        t = {
            "height": np.zeros(n, np.float64),
            "tex": np.zeros(n, np.int64),
            "ca": np.full((n, 3), 0.7),
            "cb": np.full((n, 3), 0.5),
            "top": np.full((n, 3), 0.6),
            "scale": np.full(n, 0.5),
            "x0": np.zeros(n),
            "y0": np.zeros(n),
        }
        t["height"][0] = CEILING_M
        for e in els:
            t["height"][e.id] = e.height_m
            t["tex"][e.id] = TEXTURES.index(e.texture)
            t["ca"][e.id] = e.color_a
            t["cb"][e.id] = e.color_b
            t["top"][e.id] = e.top
            t["scale"][e.id] = max(e.scale_m, 1e-3)
            if e.shape == "box":
                t["x0"][e.id], t["y0"][e.id] = e.geom[0], e.geom[1]
        return t


# ------------------------------------------------------------------------------------------ raster
def _box_cells(grid_shape, origin, res, x0, y0, x1, y1):
    H, W = grid_shape
    ix0 = max(0, int(round((min(x0, x1) - origin[0]) / res)))
    ix1 = min(W, int(round((max(x0, x1) - origin[0]) / res)))
    iy0 = max(0, int(round((min(y0, y1) - origin[1]) / res)))
    iy1 = min(H, int(round((max(y0, y1) - origin[1]) / res)))
    return slice(iy0, max(iy0, iy1)), slice(ix0, max(ix0, ix1))


def _circle_mask(grid_shape, origin, res, cx, cy, r):
    H, W = grid_shape
    ix0 = max(0, int(math.floor((cx - r - origin[0]) / res)))
    ix1 = min(W, int(math.ceil((cx + r - origin[0]) / res)))
    iy0 = max(0, int(math.floor((cy - r - origin[1]) / res)))
    iy1 = min(H, int(math.ceil((cy + r - origin[1]) / res)))
    xs = origin[0] + (np.arange(ix0, ix1) + 0.5) * res
    ys = origin[1] + (np.arange(iy0, iy1) + 0.5) * res
    m = (xs[None, :] - cx) ** 2 + (ys[:, None] - cy) ** 2 <= r * r
    return (slice(iy0, iy1), slice(ix0, ix1)), m


def _paint(ids: np.ndarray, origin, res, elements: list[Element]) -> None:
    for e in elements:
        if e.shape == "box":
            sl = _box_cells(ids.shape, origin, res, *e.geom)
            ids[sl] = e.id
        elif e.shape == "circle":
            sl, m = _circle_mask(ids.shape, origin, res, *e.geom)
            ids[sl][m] = e.id


def _id_raster(grid: OccupancyGrid, app: Appearance) -> np.ndarray:
    occ = grid.occupied_mask
    ids = np.zeros(grid.data.shape, np.int32)
    if app.mode == "components":
        from scipy.ndimage import label

        lab, _ = label(occ, structure=np.ones((3, 3), int))
        by_label = {int(e.geom[0]): e.id for e in app.elements if e.shape == "component"}
        lut = np.zeros(lab.max() + 1, np.int32)
        for k, v in by_label.items():
            if k < lut.size:
                lut[k] = v
        ids = lut[lab]
    else:
        _paint(ids, grid.origin, grid.resolution, app.elements)
    ids[~occ] = 0
    # occupied cells no element covers: the first wall element's look (or id 0, drawn as a wall)
    walls = [e.id for e in app.elements if e.kind == "wall"]
    ids[occ & (ids == 0)] = walls[0] if walls else 0
    return ids


def grid_from_elements(width_m, height_m, interior, elements, name) -> OccupancyGrid:
    """Rasterize: unknown outside, free inside ``interior`` boxes, occupied where elements are."""
    W, H = int(round(width_m / RES_M)), int(round(height_m / RES_M))
    data = np.full((H, W), -1, np.int16)
    origin = (0.0, 0.0, 0.0)
    for box in interior:
        data[_box_cells((H, W), origin, RES_M, *box)] = 0
    ids = np.zeros((H, W), np.int32)
    _paint(ids, origin, RES_M, elements)
    data[ids > 0] = 100
    return OccupancyGrid(data, RES_M, origin, image=f"{name}.pgm", source=name)
