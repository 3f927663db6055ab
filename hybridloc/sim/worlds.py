"""Simulated worlds: an occupancy grid plus an appearance (what each wall and obstacle looks like).

Three built-in worlds are generated procedurally from a seed at 0.05 m resolution and committed
to ``maps/`` (``<name>.yaml`` + ``.pgm`` + ``.appearance.yaml``):

* ``restaurant`` — a 25 × 18 m hall with tables, chairs, counters and pillars (like TheGardenParty);
* ``office`` — 40 × 30 m of rooms, corridors, an open-plan area and clutter (like ETRI);
* ``hotel`` — a 64 m corridor lined with 32 near-identical rooms and doors (like SusungHotel:
  single scans are geometrically ambiguous). Like a real hotel, each wing of four rooms is
  colour-coded and each wall section between two doors has its own picture, so the camera can tell
  places apart that the LiDAR cannot.

A world is a list of :class:`Element` s (axis-aligned boxes and circles, each with a height and a
texture). The occupancy grid is their rasterization; the camera renderer uses an id raster
(which element occupies each cell) and the element table. Any other map_server map becomes a
world too: its occupied connected components become elements whose look is drawn from a seed
(:func:`appearance_for_grid`).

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

from hybridloc.errors import ConfigError, MapError
from hybridloc.grid import OccupancyGrid, load_map
from hybridloc.io_utils import atomic_write_text

__all__ = [
    "BUILTIN_WORLDS",
    "TEXTURES",
    "Element",
    "Appearance",
    "World",
    "generate_world",
    "appearance_for_grid",
    "load_world",
    "save_world",
    "maps_dir",
]

RES_M = 0.05
CEILING_M = 2.6
BUILTIN_WORLDS = ("restaurant", "office", "hotel")
TEXTURES = ("plain", "vstripes", "wainscot", "tiles", "panels", "wood", "door", "brick")


def maps_dir() -> Path:
    """The repository's ``maps/`` folder (where the built-in worlds are committed)."""
    return Path(__file__).resolve().parents[2] / "maps"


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


def _grid_from_elements(width_m, height_m, interior, elements, name) -> OccupancyGrid:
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


# ------------------------------------------------------------------------------------------ builders
class _Builder:
    def __init__(self, rng: np.random.Generator):
        self.rng = rng
        self.els: list[Element] = []

    def add(self, kind, shape, geom, height, texture="plain", ca=(0.8, 0.8, 0.8), cb=(0.5, 0.5, 0.5), scale=0.5,
            top=None) -> Element:
        e = Element(len(self.els) + 1, kind, shape, tuple(float(g) for g in geom), float(height), texture,
                    tuple(float(c) for c in ca), tuple(float(c) for c in cb), float(scale),
                    tuple(float(c) for c in (top if top is not None else np.clip(np.asarray(ca) * 1.1, 0, 1))))
        self.els.append(e)
        return e

    def jitter(self, c, amount=0.06):
        return tuple(np.clip(np.asarray(c) + self.rng.uniform(-amount, amount, 3), 0.02, 0.98))

    def wall(self, x0, y0, x1, y1, style=None, height=CEILING_M):
        rng = self.rng
        style = style or WALL_STYLES[int(rng.integers(len(WALL_STYLES)))]
        tex, ca, cb, scale = style
        return self.add("wall", "box", (x0, y0, x1, y1), height, tex, self.jitter(ca, 0.04), self.jitter(cb, 0.04),
                        scale * rng.uniform(0.8, 1.25))

    def wall_with_gaps(self, x0, y0, x1, y1, gaps, style=None, thickness=0.15):
        """A straight wall from (x0, y0) to (x1, y1) (horizontal or vertical) with door gaps [(a, b)]."""
        horizontal = abs(y1 - y0) < abs(x1 - x0)
        lo, hi = (x0, x1) if horizontal else (y0, y1)
        cuts = sorted(gaps)
        segs, cur = [], lo
        for a, b in cuts:
            if a > cur:
                segs.append((cur, a))
            cur = max(cur, b)
        if cur < hi:
            segs.append((cur, hi))
        out = []
        for a, b in segs:
            if horizontal:
                out.append(self.wall(a, y0 - thickness / 2, b, y0 + thickness / 2, style))
            else:
                out.append(self.wall(x0 - thickness / 2, a, x0 + thickness / 2, b, style))
        return out


WALL_STYLES = [
    ("wainscot", (0.86, 0.82, 0.72), (0.45, 0.32, 0.22), 0.9),
    ("plain", (0.80, 0.84, 0.86), (0.6, 0.6, 0.6), 0.5),
    ("vstripes", (0.78, 0.70, 0.60), (0.70, 0.60, 0.50), 0.3),
    ("panels", (0.88, 0.88, 0.84), (0.25, 0.35, 0.55), 1.6),
    ("tiles", (0.85, 0.85, 0.88), (0.70, 0.75, 0.80), 0.3),
    ("brick", (0.62, 0.30, 0.22), (0.80, 0.78, 0.72), 0.5),
    ("plain", (0.72, 0.80, 0.70), (0.6, 0.6, 0.6), 0.5),
]


def _outer_walls(b: _Builder, x0, y0, x1, y1, t=0.15):
    for g in ((x0, y0, x1, y0 + t), (x0, y1 - t, x1, y1), (x0, y0, x0 + t, y1), (x1 - t, y0, x1, y1)):
        b.wall(*g)


def _restaurant(rng: np.random.Generator):
    b = _Builder(rng)
    m = 0.5  # unknown margin around the building
    X0, Y0, X1, Y1 = m, m, m + 25.0, m + 18.0
    _outer_walls(b, X0, Y0, X1, Y1)
    wood = [(0.55, 0.36, 0.20), (0.42, 0.28, 0.16), (0.70, 0.52, 0.32), (0.30, 0.22, 0.15)]
    cloth = [(0.92, 0.92, 0.90), (0.75, 0.15, 0.15), (0.20, 0.35, 0.60), (0.85, 0.75, 0.45)]
    # kitchen counter and pass along the top wall, bar along the right wall
    b.add("counter", "box", (X0 + 1.0, Y1 - 1.05, X0 + 9.0, Y1 - 0.15), 1.05, "vstripes", (0.35, 0.35, 0.38),
          (0.25, 0.25, 0.28), 0.4, top=(0.75, 0.75, 0.72))
    b.add("counter", "box", (X1 - 1.0, Y0 + 6.0, X1 - 0.15, Y1 - 3.0), 1.1, "wood", (0.45, 0.25, 0.12),
          (0.3, 0.2, 0.1), 0.8, top=(0.2, 0.15, 0.1))
    b.add("cabinet", "box", (X0 + 11.0, Y1 - 0.75, X0 + 14.0, Y1 - 0.15), 2.0, "panels", (0.6, 0.6, 0.62),
          (0.3, 0.3, 0.3), 1.0)
    # pillars
    for px, py in ((X0 + 8.3, Y0 + 6.0), (X0 + 16.6, Y0 + 6.0), (X0 + 8.3, Y0 + 12.0), (X0 + 16.6, Y0 + 12.0)):
        b.add("pillar", "box", (px - 0.25, py - 0.25, px + 0.25, py + 0.25), CEILING_M, "tiles",
              b.jitter((0.9, 0.88, 0.8)), (0.6, 0.55, 0.5), 0.25)
    # a low planter wall splitting the hall
    b.add("planter", "box", (X0 + 3.0, Y0 + 8.9, X0 + 6.5, Y0 + 9.3), 0.9, "brick", (0.5, 0.3, 0.2),
          (0.3, 0.45, 0.2), 0.3, top=(0.2, 0.5, 0.15))
    # plants in corners
    for cx, cy in ((X0 + 0.6, Y0 + 0.6), (X1 - 0.6, Y0 + 0.6), (X0 + 0.6, Y1 - 1.8)):
        b.add("plant", "circle", (cx, cy, 0.3), 1.3, "wood", (0.15, 0.45, 0.15), (0.1, 0.3, 0.1), 0.2,
              top=(0.2, 0.55, 0.2))
    # tables with chairs in a jittered grid, avoiding pillars/counters
    xs = np.arange(X0 + 2.2, X1 - 2.0, 3.3)
    ys = np.arange(Y0 + 2.0, Y1 - 2.4, 3.0)
    keep_out = [(X0 + 8.3, Y0 + 6.0), (X0 + 16.6, Y0 + 6.0), (X0 + 8.3, Y0 + 12.0), (X0 + 16.6, Y0 + 12.0),
                (X0 + 4.75, Y0 + 9.1)]
    for tx in xs:
        for ty in ys:
            cx, cy = tx + rng.uniform(-0.2, 0.2), ty + rng.uniform(-0.2, 0.2)
            if any(abs(cx - kx) < 1.6 and abs(cy - ky) < 1.5 for kx, ky in keep_out):
                continue
            if cx > X1 - 3.0 and Y0 + 5.0 < cy < Y1 - 2.0:  # the bar
                continue
            if rng.random() < 0.1:
                continue  # an empty spot
            kind = rng.choice(["rect", "square", "round"], p=[0.4, 0.3, 0.3])
            ca = wood[int(rng.integers(len(wood)))]
            cl = cloth[int(rng.integers(len(cloth)))]
            chair_c = b.jitter(wood[int(rng.integers(len(wood)))], 0.05)
            if kind == "round":
                r = rng.uniform(0.4, 0.55)
                b.add("table", "circle", (cx, cy, r), 0.75, "wood", ca, ca, 0.6, top=cl)
                seats = [(cx + (r + 0.3) * math.cos(a), cy + (r + 0.3) * math.sin(a))
                         for a in np.linspace(0, 2 * np.pi, 4, endpoint=False) + rng.uniform(0, 0.5)]
            else:
                hw, hh = (0.6, 0.4) if kind == "rect" else (0.4, 0.4)
                if kind == "rect" and rng.random() < 0.5:
                    hw, hh = hh, hw
                b.add("table", "box", (cx - hw, cy - hh, cx + hw, cy + hh), 0.75, "wood", ca, ca, 0.6, top=cl)
                seats = [(cx - hw - 0.3, cy), (cx + hw + 0.3, cy), (cx, cy - hh - 0.3), (cx, cy + hh + 0.3)]
            for sx, sy in seats:
                if rng.random() < 0.2:
                    continue
                s = 0.21
                b.add("chair", "box", (sx - s, sy - s, sx + s, sy + s), 0.9, "wood", chair_c, chair_c, 0.3)
    app = Appearance("restaurant", 0, "elements", b.els,
                     {"color_a": [0.55, 0.42, 0.30], "color_b": [0.48, 0.36, 0.25], "tile_m": 0.5},
                     {"color": [0.9, 0.88, 0.82], "height_m": CEILING_M, "light_color": [1.0, 0.95, 0.8],
                      "light_period_m": 3.0})
    return m * 2 + 25.0, m * 2 + 18.0, [(X0, Y0, X1, Y1)], app


def _furnish_room(b: _Builder, x0, y0, x1, y1, rng, door_spans):
    """Office clutter: desks with chairs along walls, cabinets, plants, boxes; keeps door areas clear."""
    def clear(cx, cy, hx, hy):
        for dx0, dy0, dx1, dy1 in door_spans:
            if cx + hx > dx0 - 1.0 and cx - hx < dx1 + 1.0 and cy + hy > dy0 - 1.0 and cy - hy < dy1 + 1.0:
                return False
        return True

    w, h = x1 - x0, y1 - y0
    desk_c = b.jitter((0.75, 0.70, 0.62), 0.08)
    n_desks = int(rng.integers(1, max(2, int(w * h / 10)) + 1))
    for _ in range(n_desks):
        horiz = rng.random() < 0.5
        dw, dh = (1.4, 0.7) if horiz else (0.7, 1.4)
        side = int(rng.integers(4))
        if side == 0:
            cx, cy = rng.uniform(x0 + dw / 2 + 0.1, x1 - dw / 2 - 0.1), y0 + dh / 2 + 0.1
        elif side == 1:
            cx, cy = rng.uniform(x0 + dw / 2 + 0.1, x1 - dw / 2 - 0.1), y1 - dh / 2 - 0.1
        elif side == 2:
            cx, cy = x0 + dw / 2 + 0.1, rng.uniform(y0 + dh / 2 + 0.1, y1 - dh / 2 - 0.1)
        else:
            cx, cy = x1 - dw / 2 - 0.1, rng.uniform(y0 + dh / 2 + 0.1, y1 - dh / 2 - 0.1)
        if not clear(cx, cy, dw / 2 + 0.6, dh / 2 + 0.6) or any(
                e.kind in ("desk", "cabinet") and _overlap(e.geom, (cx - dw / 2 - 0.9, cy - dh / 2 - 0.9,
                                                                    cx + dw / 2 + 0.9, cy + dh / 2 + 0.9))
                for e in b.els[-12:]):
            continue
        b.add("desk", "box", (cx - dw / 2, cy - dh / 2, cx + dw / 2, cy + dh / 2), 0.75, "wood", desk_c,
              desk_c, 0.7, top=(0.85, 0.82, 0.75))
        # chair in front of the desk, toward the room centre
        vx, vy = (x0 + x1) / 2 - cx, (y0 + y1) / 2 - cy
        if horiz:
            sx, sy = cx, cy + math.copysign(dh / 2 + 0.35, vy)
        else:
            sx, sy = cx + math.copysign(dw / 2 + 0.35, vx), cy
        if x0 + 0.3 < sx < x1 - 0.3 and y0 + 0.3 < sy < y1 - 0.3:
            b.add("chair", "box", (sx - 0.22, sy - 0.22, sx + 0.22, sy + 0.22), 1.0, "plain",
                  b.jitter((0.15, 0.15, 0.2), 0.05), (0.1, 0.1, 0.1), 0.3)
    for _ in range(int(rng.integers(0, 3))):
        cw, ch = (1.2, 0.45) if rng.random() < 0.5 else (0.45, 1.2)
        cx, cy = rng.uniform(x0 + cw / 2 + 0.1, x1 - cw / 2 - 0.1), rng.uniform(y0 + ch / 2 + 0.1, y1 - ch / 2 - 0.1)
        # push against the nearest wall
        d = [cx - x0, x1 - cx, cy - y0, y1 - cy]
        k = int(np.argmin(d))
        cx = [x0 + cw / 2 + 0.08, x1 - cw / 2 - 0.08, cx, cx][k]
        cy = [cy, cy, y0 + ch / 2 + 0.08, y1 - ch / 2 - 0.08][k]
        if clear(cx, cy, cw / 2 + 0.5, ch / 2 + 0.5) and not any(
                _overlap(e.geom, (cx - cw / 2 - 0.9, cy - ch / 2 - 0.9, cx + cw / 2 + 0.9, cy + ch / 2 + 0.9))
                for e in b.els[-12:] if e.shape == "box" and e.kind != "wall"):
            b.add("cabinet", "box", (cx - cw / 2, cy - ch / 2, cx + cw / 2, cy + ch / 2), rng.uniform(1.2, 2.0),
                  "panels", b.jitter((0.55, 0.58, 0.62), 0.1), (0.3, 0.3, 0.32), 0.6)
    if rng.random() < 0.6:
        cx, cy = x0 + 0.45, y1 - 0.45
        if clear(cx, cy, 0.3, 0.3):
            b.add("plant", "circle", (cx, cy, 0.25), 1.2, "wood", (0.2, 0.5, 0.2), (0.1, 0.3, 0.1), 0.2,
                  top=(0.25, 0.6, 0.2))


def _overlap(a, b):
    if len(a) != 4:
        return False
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _office(rng: np.random.Generator):
    b = _Builder(rng)
    m = 0.5
    X0, Y0, X1, Y1 = m, m, m + 40.0, m + 30.0
    _outer_walls(b, X0, Y0, X1, Y1)
    cy0, cy1 = Y0 + 13.5, Y0 + 15.8  # main corridor (horizontal)
    cx0, cx1 = X0 + 19.0, X0 + 21.3  # cross corridor (vertical)
    corridor_style = ("wainscot", (0.85, 0.85, 0.80), (0.35, 0.40, 0.45), 1.0)
    door = 1.2
    door_gaps: list[tuple[float, float]] = []

    def room_row(xa, xb, ya, yb, corridor_y, rng_widths, open_plan=False):
        """Rooms between xa..xb, ya..yb; doors in the wall at corridor_y."""
        xs = [xa]
        while xs[-1] < xb - 1e-6:
            w = rng.uniform(*rng_widths)
            xs.append(min(xb, xs[-1] + w) if xb - (xs[-1] + w) > 3.0 else xb)
        gaps = []
        for a, c in zip(xs[:-1], xs[1:]):
            if open_plan:
                gaps.append((a + 1.0, a + 3.2))
            else:
                d0 = rng.uniform(a + 0.5, c - door - 0.5)
                gaps.append((d0, d0 + door))
        door_gaps.extend(gaps if not open_plan else gaps[:2])
        b.wall_with_gaps(xa, corridor_y, xb, corridor_y, gaps if not open_plan else gaps[:2], corridor_style)
        if not open_plan:
            for xw in xs[1:-1]:
                # an internal door between neighbours now and then
                g = []
                if rng.random() < 0.35:
                    d0 = rng.uniform(min(ya, yb) + 1.0, max(ya, yb) - door - 1.0)
                    g = [(d0, d0 + door)]
                b.wall_with_gaps(xw, min(ya, yb), xw, max(ya, yb), g)
        for (a, c), gap in zip(zip(xs[:-1], xs[1:]), gaps):
            lo, hi = min(ya, yb) + 0.1, max(ya, yb) - 0.1
            dspan = (gap[0], corridor_y - 0.5, gap[1], corridor_y + 0.5)
            if open_plan:
                _open_plan(b, a + 0.1, lo, c - 0.1, hi, rng, [dspan])
            else:
                _furnish_room(b, a + 0.1, lo, c - 0.1, hi, rng, [dspan])

    room_row(X0 + 0.15, cx0, Y0 + 0.15, cy0, cy0, (4.0, 6.5))                 # bottom left: offices
    room_row(cx1, X1 - 0.15, Y0 + 0.15, cy0, cy0, (8.0, 10.0), open_plan=True)  # bottom right: open plan
    room_row(X0 + 0.15, cx0, cy1, Y1 - 0.15, cy1, (5.0, 9.0))                   # top left: meeting rooms
    room_row(cx1, X1 - 0.15, cy1, Y1 - 0.15, cy1, (4.0, 6.0))                   # top right: offices
    # the cross corridor walls with openings to the main corridor
    b.wall_with_gaps(cx0, Y0 + 0.15, cx0, cy0, [(Y0 + 4.0, Y0 + 5.5)], corridor_style)
    b.wall_with_gaps(cx1, Y0 + 0.15, cx1, cy0, [(Y0 + 9.0, Y0 + 10.6)], corridor_style)
    b.wall_with_gaps(cx0, cy1, cx0, Y1 - 0.15, [(Y1 - 5.0, Y1 - 3.6)], corridor_style)
    b.wall_with_gaps(cx1, cy1, cx1, Y1 - 0.15, [], corridor_style)
    # corridor clutter: benches, a water cooler, bins
    for _ in range(5):
        x = rng.uniform(X0 + 1.0, X1 - 2.0)
        if cx0 - 1.5 < x < cx1 + 1.5 or any(a - 1.5 < x < b_ + 0.5 for a, b_ in door_gaps):
            continue
        y = cy0 + 0.32 if rng.random() < 0.5 else cy1 - 0.32
        b.add("obstacle", "box", (x, y - 0.2, x + rng.uniform(0.4, 1.2), y + 0.2), rng.uniform(0.4, 1.1),
              "plain", b.jitter((0.4, 0.5, 0.7), 0.15), (0.2, 0.2, 0.2), 0.3)
    app = Appearance("office", 0, "elements", b.els,
                     {"color_a": [0.45, 0.47, 0.50], "color_b": [0.40, 0.42, 0.46], "tile_m": 0.6},
                     {"color": [0.92, 0.92, 0.92], "height_m": CEILING_M, "light_color": [1.0, 1.0, 1.0],
                      "light_period_m": 2.4})
    return m * 2 + 40.0, m * 2 + 30.0, [(X0, Y0, X1, Y1)], app


def _open_plan(b: _Builder, x0, y0, x1, y1, rng, door_spans):
    """Clusters of four desks with chairs, on a grid with aisles."""
    desk_c = (0.82, 0.80, 0.76)
    for cx in np.arange(x0 + 2.4, x1 - 2.0, 3.6):
        for cy in np.arange(y0 + 2.0, y1 - 1.8, 3.4):
            if any(cx + 1.6 > d[0] - 1.0 and cx - 1.6 < d[2] + 1.0 and cy + 1.6 > d[1] - 1.0 and cy - 1.6 < d[3] + 1.0
                   for d in door_spans):
                continue
            if rng.random() < 0.15:
                continue
            b.add("desk", "box", (cx - 1.4, cy - 0.7, cx + 1.4, cy + 0.7), 0.75, "wood", desk_c, desk_c, 0.7,
                  top=(0.9, 0.9, 0.88))
            b.add("divider", "box", (cx - 1.4, cy - 0.03, cx + 1.4, cy + 0.03), 1.25, "plain",
                  b.jitter((0.3, 0.45, 0.6), 0.1), (0.2, 0.2, 0.2), 0.3)
            for sx in (cx - 0.7, cx + 0.7):
                for sy in (cy - 1.05, cy + 1.05):
                    if rng.random() < 0.8:
                        o = rng.uniform(-0.1, 0.1)
                        b.add("chair", "box", (sx - 0.22 + o, sy - 0.22, sx + 0.22 + o, sy + 0.22), 1.0, "plain",
                              (0.12, 0.12, 0.15), (0.1, 0.1, 0.1), 0.3)


def _hotel(rng: np.random.Generator):
    b = _Builder(rng)
    m = 0.5
    n_rooms, room_w, room_d, cor_w = 16, 4.0, 5.0, 2.4
    L = n_rooms * room_w  # 64 m
    lobby = 4.0
    X0, Y0 = m, m
    X1 = X0 + lobby + L
    ys0, ys1 = Y0, Y0 + room_d               # south rooms
    yc0, yc1 = ys1, ys1 + cor_w              # corridor
    yn0, yn1 = yc1, yc1 + room_d             # north rooms
    Y1 = yn1
    corridor = ("wainscot", (0.88, 0.84, 0.74), (0.42, 0.30, 0.22), 0.9)
    room_style = ("plain", (0.90, 0.88, 0.82), (0.6, 0.6, 0.6), 0.5)
    door_w = 1.1
    # outer shell: lobby at the west end is wider (elevators), window wall at the east end
    back_walls = [b.wall(X0, ys0, X1, ys0 + 0.15, room_style), b.wall(X0, Y1 - 0.15, X1, Y1, room_style)]
    b.wall(X0, ys0, X0 + 0.15, Y1, ("panels", (0.8, 0.78, 0.7), (0.55, 0.55, 0.6), 1.4))  # elevators
    b.add("wall", "box", (X1 - 0.15, yc0 - 0.3, X1, yc1 + 0.3), CEILING_M, "panels", (0.7, 0.8, 0.9),
          (0.5, 0.7, 0.95), 0.8)  # window at the corridor end
    b.wall(X1 - 0.15, ys0, X1, yc0 - 0.3, room_style)
    b.wall(X1 - 0.15, yc1 + 0.3, X1, Y1, room_style)
    # lobby side walls (the lobby spans the full depth at the west end)
    xr0 = X0 + lobby
    b.add("counter", "box", (X0 + 0.6, ys0 + 0.8, X0 + 1.3, ys0 + 3.0), 1.1, "wood", (0.4, 0.25, 0.15),
          (0.3, 0.2, 0.1), 0.8, top=(0.25, 0.2, 0.15))
    b.add("plant", "circle", (X0 + 1.0, Y1 - 1.0, 0.3), 1.4, "wood", (0.15, 0.45, 0.15), (0.1, 0.3, 0.1), 0.2,
          top=(0.2, 0.55, 0.2))
    b.add("obstacle", "box", (X0 + 2.2, Y1 - 0.8, X0 + 3.6, Y1 - 0.3), 0.45, "plain", (0.5, 0.2, 0.2),
          (0.3, 0.1, 0.1), 0.3)  # a sofa
    door_off = 0.5
    corridor_walls = []
    open_rooms = {(side, k) for side in (0, 1) for k in range(n_rooms) if (k + side) % 3 == 0}
    for side in (0, 1):
        wall_y = yc0 if side == 0 else yc1
        ya, yb = (ys0, ys1) if side == 0 else (yn0, yn1)
        gaps = []
        for k in range(n_rooms):
            rx0 = xr0 + k * room_w
            d0 = rx0 + door_off
            gaps.append((d0, d0 + door_w))
            # dividing wall between rooms
            if k > 0:
                b.wall(rx0 - 0.075, ya, rx0 + 0.075, yb, room_style)
            elif k == 0:
                b.wall(rx0 - 0.075, ya, rx0 + 0.075, yb, corridor)
            if (side, k) not in open_rooms:
                # a closed door, recessed 0.1 m into the room
                yd = wall_y - 0.1 if side == 0 else wall_y + 0.1
                b.add("door", "box", (d0, yd - 0.03, d0 + door_w, yd + 0.03), CEILING_M, "door",
                      (0.88, 0.84, 0.74), b.jitter((0.45, 0.28, 0.15), 0.01), door_w)
                # door jambs close the recess
                for jx in (d0 - 0.05, d0 + door_w):
                    lo, hi = sorted((wall_y, yd))
                    b.add("wall", "box", (jx, lo, jx + 0.05, hi), CEILING_M, "plain", (0.88, 0.84, 0.74),
                          (0.6, 0.6, 0.6), 0.5)
            # identical furniture in every room, jittered by a few centimetres (near-identical)
            j = lambda: rng.uniform(-0.03, 0.03)  # noqa: E731
            far = ya + 0.15 if side == 0 else yb - 0.15
            sgn = 1 if side == 0 else -1
            bed_x0 = rx0 + 1.9 + j()
            b.add("bed", "box", (bed_x0, min(far, far + sgn * 2.1), bed_x0 + 1.6, max(far, far + sgn * 2.1)), 0.6,
                  "plain", (0.95, 0.95, 0.95), (0.8, 0.8, 0.85), 0.5, top=(0.92, 0.92, 0.96))
            ns_x = rx0 + 3.55 + j()
            b.add("nightstand", "box", (ns_x, min(far, far + sgn * 0.45), ns_x + 0.4, max(far, far + sgn * 0.45)),
                  0.55, "wood", (0.45, 0.3, 0.2), (0.3, 0.2, 0.1), 0.3)
            dy = far + sgn * (room_d - 2.0) + j()
            b.add("desk", "box", (rx0 + 3.2 + j(), min(dy, dy + sgn * 1.3), rx0 + 3.8, max(dy, dy + sgn * 1.3)),
                  0.75, "wood", (0.45, 0.3, 0.2), (0.3, 0.2, 0.1), 0.5, top=(0.5, 0.35, 0.25))
            wy = wall_y - sgn * 0.25
            b.add("wardrobe", "box", (rx0 + 2.4 + j(), min(wy, wy - sgn * 0.6), rx0 + 3.6, max(wy, wy - sgn * 0.6)),
                  2.0, "wood", (0.55, 0.4, 0.28), (0.4, 0.28, 0.2), 0.6)
        corridor_walls.append(b.wall_with_gaps(xr0, wall_y, X1 - 0.15, wall_y, gaps, corridor))
    # lobby/corridor partition: the lobby opens onto the corridor only
    b.wall_with_gaps(xr0, ys0, xr0, Y1, [(yc0 - 0.8, yc1 + 0.8)], corridor)
    # regularly spaced corridor fixtures (fire extinguisher cabinets) on the south wall
    for k in range(0, n_rooms, 2):
        fx = xr0 + k * room_w + 2.6
        b.add("fixture", "box", (fx, yc0, fx + 0.3, yc0 + 0.12), 1.2, "plain", (0.8, 0.1, 0.1), (0.5, 0.1, 0.1), 0.3)
    _hotel_decor(b, corridor_walls, back_walls, [xr0 + k * room_w for k in range(n_rooms + 1)], rng.spawn(1)[0])
    app = Appearance("hotel", 0, "elements", b.els,
                     {"color_a": [0.45, 0.15, 0.18], "color_b": [0.38, 0.12, 0.15], "tile_m": 1.0},
                     {"color": [0.93, 0.92, 0.88], "height_m": CEILING_M, "light_color": [1.0, 0.95, 0.85],
                      "light_period_m": 4.0})
    return X1 + m, Y1 + m, [(X0, Y0, X1, Y1)], app


# wing colours (corridor walls and the rooms' back walls) and poster hues of the hotel's decor
_HOTEL_WING_PAINT = ((0.80, 0.50, 0.40), (0.45, 0.60, 0.85), (0.50, 0.75, 0.50), (0.85, 0.75, 0.40))
_HOTEL_ROOMS_PER_WING = 4
_HOTEL_POSTER_HUES = 8


def _hotel_decor(b: _Builder, corridor_walls, back_walls, room_x, rng: np.random.Generator) -> None:
    """Decorate the hotel like a real one: each wing of four rooms is colour-coded (its corridor walls
    and the back walls of its rooms), and every wall section between two doors carries a framed
    picture of its own colour.

    Only the look changes. The corridor walls keep their geometry, and each long back wall is split
    at the room boundaries (multiples of the grid resolution) into pieces whose union rasterizes to
    the same cells, so the occupancy grid, and with it the scan aliasing the hotel exists for, is
    exactly that of plain walls. A full 12 m scan in the corridor repeats every 24 m (the period of
    open doors and corridor fixtures), always in another wing; inside a room, or with the view
    blocked, scans alias every 4 m (the room pitch), where only the pictures differ. The camera can
    tell these places apart, the LiDAR cannot.
    All decor draws (picture hues from ``rng``, a child stream; paint jitter from the builder's
    generator) come after the last geometry draw, so the geometry is the same as without the decor.
    """
    import colorsys
    from dataclasses import replace

    def paint(wing):
        return b.jitter(_HOTEL_WING_PAINT[wing % len(_HOTEL_WING_PAINT)], 0.02)

    for side, segments in enumerate(corridor_walls):
        # segments[0] is the short piece before the first door; segments[k + 1] follows door k
        for k, e in enumerate(segments[1:]):
            if k % _HOTEL_POSTER_HUES == 0:
                hues = rng.permutation(_HOTEL_POSTER_HUES)
            hue = (hues[k % _HOTEL_POSTER_HUES] + 0.5 * side) / _HOTEL_POSTER_HUES
            poster = colorsys.hsv_to_rgb(hue % 1.0, 0.75, rng.uniform(0.55, 0.8))
            length = float(abs(e.geom[2] - e.geom[0]))
            b.els[e.id - 1] = replace(e, texture="panels", color_a=paint(k // _HOTEL_ROOMS_PER_WING),
                                      color_b=tuple(float(c) for c in poster), scale_m=length)
    for e in back_walls:
        x0, y0, x1, y1 = e.geom
        assert abs(room_x[-1] - x1) < 1e-9, "the rooms end where the back wall ends"
        b.els[e.id - 1] = replace(e, geom=(x0, y0, float(room_x[0]), y1))  # the lobby's piece keeps its look
        for k, (a, c) in enumerate(zip(room_x[:-1], room_x[1:])):
            b.add("wall", "box", (a, y0, c, y1), e.height_m, "plain", paint(k // _HOTEL_ROOMS_PER_WING),
                  e.color_b, e.scale_m, top=e.top)


_GENERATORS = {"restaurant": _restaurant, "office": _office, "hotel": _hotel}


def generate_world(name: str, seed: int = 0) -> World:
    """Generate a built-in world from ``seed`` (deterministic). Raises ConfigError for unknown names."""
    if name not in _GENERATORS:
        raise ConfigError(f"world: unknown built-in world {name!r}; choose one of {list(BUILTIN_WORLDS)} "
                          f"or give a map_server YAML path")
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), 0x5EED, BUILTIN_WORLDS.index(name)]))
    w_m, h_m, interior, app = _GENERATORS[name](rng)
    app.seed = int(seed)
    grid = _grid_from_elements(w_m, h_m, interior, app.elements, name)
    return World(name, grid, app, None)


def appearance_for_grid(grid: OccupancyGrid, seed: int = 0, name: str = "map") -> Appearance:
    """An appearance for any map: each 8-connected component of occupied cells becomes one element.

    Large components (> 2 m extent) are walls up to the ceiling; small ones obstacles of random height.
    """
    from scipy.ndimage import find_objects, label

    rng = np.random.default_rng(np.random.SeedSequence([int(seed), 0xA77]))
    lab, n = label(grid.occupied_mask, structure=np.ones((3, 3), int))
    b = _Builder(rng)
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
