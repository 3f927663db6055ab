"""Occupancy grids in ROS map_server format: I/O, world <-> cell, free space, distance field, rays.

Storage convention
------------------
``OccupancyGrid.data`` is an ``(H, W)`` int16 array indexed ``data[iy, ix]`` with ``iy = 0`` the
**bottom** row (smallest y) — the row order of ``nav_msgs/OccupancyGrid``. The map image on disk
has its first row at the top (largest y); reading and writing flip between the two.

Cell values follow ``nav_msgs/OccupancyGrid``: 0 free, 100 occupied, -1 unknown, 1..99 an
occupancy probability in percent (``mode: scale``). A cell counts as

* occupied if ``value >= 100 * occupied_thresh``,
* free if ``0 <= value <= 100 * free_thresh``,
* unknown otherwise (including -1).

World coordinates: cell ``(ix, iy)`` covers ``[ox + ix*res, ox + (ix+1)*res) × [oy + iy*res, ...)``
where ``(ox, oy)`` is the map YAML's ``origin`` (the pose of the lower-left corner of the map).
A non-zero origin yaw is refused with a :class:`MapError` (map_server's own consumers such as
AMCL ignore it, so honouring it here would silently disagree with them).

Map files (YAML + PGM/PNG) are read and written as map_server does; the pixel <-> cell-value
rules are in :mod:`hybridloc.map_io`. Ray casting runs on the grid walk of :mod:`hybridloc.raycast`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numba as nb
import numpy as np

from hybridloc import map_io
from hybridloc.errors import InputError, MapError

__all__ = ["OccupancyGrid", "load_map", "FREE", "OCCUPIED", "UNKNOWN"]

FREE, OCCUPIED, UNKNOWN = 0, 100, -1

@dataclass
class OccupancyGrid:
    """A 2D occupancy grid with map_server metadata.

    Attributes:
        data: (H, W) int16 cell values, ``data[iy, ix]``, row 0 at the smallest y.
        resolution: metres per cell (> 0).
        origin: (x, y, yaw) of the lower-left corner of cell (0, 0) in the world (m, m, rad).
        negate, occupied_thresh, free_thresh, mode: map_server YAML fields used when saving.
        image: file name of the image written beside the YAML (default: ``<stem>.pgm``).
    """

    data: np.ndarray
    resolution: float
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0)
    negate: int = 0
    occupied_thresh: float = 0.65
    free_thresh: float = 0.196
    mode: str = "trinary"
    image: str | None = None
    source: str | None = None
    _dist: np.ndarray | None = field(default=None, repr=False, compare=False)
    _free_index: dict = field(default_factory=dict, repr=False, compare=False)  # clearance (m) -> (K,) cells

    def __post_init__(self):
        where = f"{self.source}: " if self.source else ""
        d = np.asarray(self.data)
        if d.ndim != 2 or d.size == 0:
            raise MapError(f"{where}map data must be a non-empty 2-D array, got shape {d.shape}")
        self.data = d.astype(np.int16, copy=False)
        try:
            res = float(self.resolution)
        except (TypeError, ValueError):
            raise MapError(f"{where}field 'resolution' must be a number, got {self.resolution!r}") from None
        if not math.isfinite(res) or res <= 0:
            raise MapError(f"{where}field 'resolution' must be > 0, got {self.resolution!r}")
        self.resolution = res
        o = self.origin
        if not isinstance(o, (list, tuple, np.ndarray)) or len(o) != 3:
            raise MapError(f"{where}field 'origin' must be [x, y, yaw], got {o!r}")
        try:
            o = tuple(float(v) for v in o)
        except (TypeError, ValueError):
            raise MapError(f"{where}field 'origin' must hold numbers, got {self.origin!r}") from None
        if not all(math.isfinite(v) for v in o):
            raise MapError(f"{where}field 'origin' must be finite, got {o!r}")
        if abs(o[2]) > 1e-9:
            raise MapError(
                f"{where}field 'origin' has yaw {o[2]!r}; rotated maps are not supported "
                "(map_server consumers such as AMCL ignore the yaw) - rotate the image instead"
            )
        self.origin = (o[0], o[1], 0.0)
        if self.mode not in map_io.MODES:
            raise MapError(f"{where}field 'mode' must be one of {map_io.MODES}, got {self.mode!r}")
        for name in ("occupied_thresh", "free_thresh"):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not 0.0 <= float(v) <= 1.0:
                raise MapError(f"{where}field '{name}' must be a number in [0, 1], got {v!r}")
        if not self.free_thresh < self.occupied_thresh:
            raise MapError(
                f"{where}fields 'free_thresh' ({self.free_thresh}) and 'occupied_thresh' "
                f"({self.occupied_thresh}) are out of order: free_thresh must be smaller"
            )
        if self.negate not in (0, 1, True, False):
            raise MapError(f"{where}field 'negate' must be 0 or 1, got {self.negate!r}")
        self.negate = int(self.negate)

    # ------------------------------------------------------------------ shape and masks
    @property
    def height(self) -> int:
        """H, cells along y."""
        return int(self.data.shape[0])

    @property
    def width(self) -> int:
        """W, cells along x."""
        return int(self.data.shape[1])

    @property
    def size_m(self) -> tuple[float, float]:
        """(width, height) of the map in metres."""
        return self.width * self.resolution, self.height * self.resolution

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(x_min, y_min, x_max, y_max) of the map in world metres."""
        w, h = self.size_m
        return self.origin[0], self.origin[1], self.origin[0] + w, self.origin[1] + h

    @property
    def occupied_mask(self) -> np.ndarray:
        """(H, W) bool: occupied cells."""
        return self.data >= 100.0 * self.occupied_thresh

    @property
    def free_mask(self) -> np.ndarray:
        """(H, W) bool: free cells."""
        return self._free_value(self.data)

    def _free_value(self, v: np.ndarray) -> np.ndarray:
        """Which occupancy values (any shape, 0..100, -1 unknown) count as free."""
        return (v >= 0) & (v <= 100.0 * self.free_thresh)

    @property
    def unknown_mask(self) -> np.ndarray:
        """(H, W) bool: cells neither free nor occupied."""
        return ~(self.occupied_mask | self.free_mask)

    # ------------------------------------------------------------------ coordinates
    def world_to_cell(self, xy) -> np.ndarray:
        """World points (..., 2) in metres -> integer cells (..., 2) as ``(ix, iy)``.

        Points outside the map give indices outside ``[0, W) × [0, H)``; test with
        :meth:`in_bounds`.
        """
        p = np.asarray(xy, dtype=np.float64)
        if p.shape[-1:] != (2,):
            raise InputError(f"xy: expected shape (..., 2), got {p.shape}")
        g = (p - np.asarray(self.origin[:2])) / self.resolution
        with np.errstate(invalid="ignore"):
            g = np.where(np.isfinite(g), g, -1)
        return np.floor(g).astype(np.int64)

    def cell_to_world(self, cells) -> np.ndarray:
        """Cells (..., 2) as ``(ix, iy)`` -> world coordinates (..., 2) of the cell centres (m)."""
        c = np.asarray(cells, dtype=np.float64)
        if c.shape[-1:] != (2,):
            raise InputError(f"cells: expected shape (..., 2), got {c.shape}")
        return (c + 0.5) * self.resolution + np.asarray(self.origin[:2])

    def in_bounds(self, cells) -> np.ndarray:
        """(...,) bool: whether cells (..., 2) ``(ix, iy)`` lie in the map."""
        c = np.asarray(cells)
        return (c[..., 0] >= 0) & (c[..., 0] < self.width) & (c[..., 1] >= 0) & (c[..., 1] < self.height)

    def is_free(self, xy) -> np.ndarray:
        """(...,) bool: whether world points (..., 2) lie in free cells (False off the map or not finite).
        One numba pass (:func:`_is_free_kernel`; the cells of :meth:`world_to_cell`, held to
        :meth:`is_free_reference` in the tests)."""
        p = np.asarray(xy, dtype=np.float64)
        if p.shape[-1:] != (2,):
            raise InputError(f"xy: expected shape (..., 2), got {p.shape}")
        flat = np.ascontiguousarray(p.reshape(-1, 2))
        out = _is_free_kernel(flat, self.data, float(self.origin[0]), float(self.origin[1]), float(self.resolution),
                              100.0 * self.free_thresh)
        return out.reshape(p.shape[:-1])

    def is_free_reference(self, xy) -> np.ndarray:
        """NumPy twin of :meth:`is_free` (for tests)."""
        c = self.world_to_cell(xy)
        ok = self.in_bounds(c)
        out = np.zeros(c.shape[:-1], dtype=bool)
        out[ok] = self._free_value(self.data[c[ok][:, 1], c[ok][:, 0]])  # only the looked-up cells
        return out

    # ------------------------------------------------------------------ sampling
    def free_cell_index(self, clearance_m: float = 0.0) -> np.ndarray:
        """Flat indices ``iy * W + ix`` (K,) of the free cells at least ``clearance_m`` (m) from any obstacle,
        in row-major order (int32 when H·W < 2³¹, else int64; read-only).

        Built once per grid and clearance, then cached (like :meth:`distance_field`; the cells are not
        expected to change after construction): sampling free space then costs O(n) per call, not O(H·W).
        K = 0 when no cell qualifies.
        """
        key = float(clearance_m)
        cache = self._free_index
        if key not in cache:
            mask = self.free_mask
            if key > 0:
                mask &= self.distance_field() >= key
            flat = np.flatnonzero(mask)
            idx = flat.astype(np.int32) if self.data.size < 2**31 else flat
            idx.setflags(write=False)
            cache[key] = idx
        return cache[key]

    def sample_free_poses(self, n: int, rng: np.random.Generator, clearance_m: float = 0.0) -> np.ndarray:
        """Draw n poses (n, 3) uniformly over free space (area-uniform), theta uniform in (-pi, pi].

        Args:
            n: number of poses.
            rng: the caller's generator (nothing here uses global random state).
            clearance_m: only cells at least this far from any obstacle are used.

        The cells come from the cached :meth:`free_cell_index` (no per-call work proportional to the
        map's cell count). Draws, in order: the cells (``rng.integers``), the offsets in them (n, 2), θ (n,).
        The poses come in row-major order of their cells (the drawn cells sorted; a reordering of independent
        draws, so the same distribution): a scan update then reads the likelihood field of neighbouring particles
        from the cache instead of memory (1M particles over a 31 M-cell map: 66 against 252 ms), and a
        resampler that keeps index order keeps that order. MapError naming the map if no cell qualifies.
        """
        idx = self.free_cell_index(clearance_m)
        if idx.size == 0:
            raise MapError(f"{self.source or 'map'}: no free cells to sample from "
                           f"(clearance {clearance_m} m)")
        iy, ix = np.divmod(np.sort(idx[rng.integers(0, idx.size, size=int(n))]), self.width)
        xy = np.stack([ix, iy], axis=-1) + rng.random((int(n), 2))
        xy = xy * self.resolution + np.asarray(self.origin[:2])
        theta = np.pi - rng.random(int(n)) * 2.0 * np.pi  # (-pi, pi]
        return np.column_stack([xy, theta])

    # ------------------------------------------------------------------ distance field
    def distance_field(self) -> np.ndarray:
        """(H, W) float64: Euclidean distance (m) from each cell centre to the nearest occupied cell.

        Computed once per grid (exact EDT, scipy) and cached; +inf everywhere if nothing is
        occupied. Unknown cells are not obstacles.
        """
        if self._dist is None:
            from scipy.ndimage import distance_transform_edt

            occ = self.occupied_mask
            if not occ.any():
                d = np.full(occ.shape, np.inf)
            else:
                d = distance_transform_edt(~occ) * self.resolution
            d.setflags(write=False)
            self._dist = d
        return self._dist

    def distance_at(self, xy, off_map: float = np.inf) -> np.ndarray:
        """Distance field (m) looked up at world points (..., 2); ``off_map`` outside the map."""
        c = self.world_to_cell(xy)
        ok = self.in_bounds(c)
        out = np.full(c.shape[:-1], off_map, dtype=np.float64)
        out[ok] = self.distance_field()[c[ok][:, 1], c[ok][:, 0]]
        return out

    # ------------------------------------------------------------------ ray casting
    def raycast(self, origins, angles, max_range_m: float) -> np.ndarray:
        """Cast rays (R,) from world points and return the range (m) to the first occupied cell.

        Args:
            origins: (R, 2) world start points (m).
            angles: (R,) world directions (rad).
            max_range_m: rays that hit nothing within this range return exactly ``max_range_m``.

        Behaviour: only occupied cells stop a ray (unknown cells are transparent); a ray that
        leaves the map returns ``max_range_m``; a ray that starts in an occupied cell returns 0;
        a ray that starts off the map travels until it enters the map and goes on from there.
        """
        from hybridloc import raycast

        o = np.ascontiguousarray(origins, dtype=np.float64).reshape(-1, 2)
        a = np.ascontiguousarray(angles, dtype=np.float64).reshape(-1)
        if o.shape[0] != a.shape[0]:
            raise InputError(f"raycast: {o.shape[0]} origins but {a.shape[0]} angles")
        g = (o - np.asarray(self.origin[:2])) / self.resolution
        return raycast.cast_rays(g, a, float(max_range_m) / self.resolution, self.occupied_u8) * self.resolution

    def raycast_poses(self, poses, beam_angles, max_range_m: float) -> np.ndarray:
        """Cast a fan of beams (B,) (rad, sensor frame) from each pose (N, 3): ranges (N, B) in m."""
        from hybridloc import raycast
        from hybridloc.geometry import as_poses

        p = np.ascontiguousarray(as_poses(poses).reshape(-1, 3))
        b = np.ascontiguousarray(beam_angles, dtype=np.float64).reshape(-1)
        g = (p[:, :2] - np.asarray(self.origin[:2])) / self.resolution
        return raycast.cast_fans(np.ascontiguousarray(g), p[:, 2].copy(), b, float(max_range_m) / self.resolution,
                                 self.occupied_u8) * self.resolution

    @property
    def occupied_u8(self) -> np.ndarray:
        """(H, W) uint8, C-contiguous: 1 where occupied (the ray casters' raster); cached."""
        if getattr(self, "_occ_cache", None) is None or self._occ_cache.shape != self.data.shape:
            self._occ_cache = np.ascontiguousarray(self.occupied_mask, dtype=np.uint8)
        return self._occ_cache

    # ------------------------------------------------------------------ info
    def info(self) -> dict:
        """Summary: size in cells and metres, resolution, origin, free/occupied/unknown area (m²)."""
        a = self.resolution**2
        w, h = self.size_m
        return {
            "source": self.source,
            "width_cells": self.width,
            "height_cells": self.height,
            "width_m": w,
            "height_m": h,
            "resolution_m": self.resolution,
            "origin": list(self.origin),
            "mode": self.mode,
            "free_area_m2": float(self.free_mask.sum() * a),
            "occupied_area_m2": float(self.occupied_mask.sum() * a),
            "unknown_area_m2": float(self.unknown_mask.sum() * a),
        }

    # ------------------------------------------------------------------ I/O
    @classmethod
    def load(cls, yaml_path) -> OccupancyGrid:
        """Read a map_server map (YAML + PGM/PNG). Raises MapError naming the file and field."""
        return load_map(yaml_path)

    def to_image(self) -> np.ndarray:
        """(H, W) uint8 image (first row = top of the map) that map_server reads back to ``data``."""
        return map_io.cells_to_image(self.data, self.mode, self.negate, self.occupied_thresh, self.free_thresh,
                                     self.source or "map")

    def save(self, yaml_path, image_name: str | None = None) -> Path:
        """Write ``<yaml_path>`` and its image atomically (temporary file + rename).

        The image format follows the image name's suffix (``.pgm`` default, ``.png``). Reading the
        result back gives identical cells and YAML fields.
        """
        yaml_path = Path(yaml_path)
        name = image_name or self.image or (yaml_path.stem + ".pgm")
        meta = {
            "mode": self.mode,
            "resolution": float(self.resolution),
            "origin": [float(v) for v in self.origin],
            "negate": int(self.negate),
            "occupied_thresh": float(self.occupied_thresh),
            "free_thresh": float(self.free_thresh),
        }
        return map_io.write_map(yaml_path, name, self.to_image(), meta)


def load_map(yaml_path) -> OccupancyGrid:
    """Read a ROS map_server map (YAML + image); the rules are in :mod:`hybridloc.map_io`.

    Raises MapError naming the file and field.
    """
    yaml_path = Path(yaml_path)
    meta = map_io.read_map_yaml(yaml_path)
    src = str(yaml_path)
    # validate the scalar fields before touching the image, so the message names the field
    probe = OccupancyGrid(np.zeros((1, 1)), meta["resolution"], meta["origin"], meta["negate"],
                          meta["occupied_thresh"], meta["free_thresh"], meta["mode"], source=src)
    raw = map_io.read_map_image(yaml_path, meta["image"])
    data = map_io.image_to_cells(raw, probe.mode, probe.negate, probe.occupied_thresh, probe.free_thresh)
    return OccupancyGrid(
        data, probe.resolution, probe.origin, probe.negate, probe.occupied_thresh, probe.free_thresh, probe.mode,
        image=meta["image"], source=src,
    )


@nb.njit(cache=True)
def _is_free_kernel(xy, data, ox, oy, res, free_max):
    """(M,) bool: cell floor((xy - origin) / res) inside ``data`` (H, W) with 0 <= value <= free_max."""
    h, w = data.shape
    out = np.zeros(xy.shape[0], dtype=np.bool_)
    for i in range(xy.shape[0]):
        gx = (xy[i, 0] - ox) / res
        gy = (xy[i, 1] - oy) / res
        if 0.0 <= gx < w and 0.0 <= gy < h:  # False for NaN too
            v = data[int(gy), int(gx)]
            out[i] = 0 <= v <= free_max
    return out
