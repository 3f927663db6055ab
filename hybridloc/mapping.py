"""Occupancy-grid mapping with known poses: log-odds ray casting (Probabilistic Robotics, table 9.1/9.2).

Every beam from the (ground-truth) pose of the sensor lowers the log-odds of the cells it passes
through by ``l_free`` and, if it has a return, raises the log-odds of the cell of its end point
by ``l_occ``; log-odds are clamped to ``[l_min, l_max]``. A "no return" beam clears space up to
``no_return_clear_m`` (0: not at all). Returns farther than ``max_usable_range_m`` are shortened
to that range and treated as free space only (gmapping's ``maxUrange``). The grid is then
thresholded like map_server reads it: p > occupied_thresh occupied, p < free_thresh free, cells
never observed unknown.

With ``obstacle_thickness_m`` = α > 0 a return is evidence of free space only up to α/2 before its end
point, as in the book's inverse sensor model (PR table 9.2), which gives the cells within α/2 of the
measured range to the obstacle. The default, 0, clears up to the end cell (the shipped maps are built
so). Measured on the Freiburg clinic, whose map keeps few walls (29 % of the beam end points at the
ground-truth poses within 0.1 m of a mapped wall): α = 0.2 m raises that share but MCL tracking there
still fails (64 % of the scans more than 0.5 m off from the 1,316 graph nodes' map, 87 % from all 6,917
scans' map, against 64 % at α = 0; 36 % at best, from a one-off variant, docs/real_data.md), so α is an
option, not a default.

The rays walk the grid with the one shared walk (:mod:`hybridloc.raycast`, Amanatides & Woo) in the
numba kernel :func:`integrate_rays`, beside its NumPy reference; the cell of the end point is not
cleared.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba as nb
import numpy as np

from hybridloc.errors import ConfigError, InputError
from hybridloc.raycast import walk_reference, walk_start, walk_step

__all__ = ["MapBuildParams", "build_map", "integrate_scans", "integrate_rays", "integrate_rays_reference",
           "logodds_to_grid"]


@dataclass(frozen=True)
class MapBuildParams:
    """Parameters of log-odds mapping (Probabilistic Robotics, section 9.2: l_occ, l_free, l_0 = 0).

    Attributes:
        resolution_m: cell size (m).
        l_occ: log-odds added to a cell with a beam end point (l_occ in the book).
        l_free: log-odds subtracted from a cell a beam passes through (|l_free|).
        l_min, l_max: clamping bounds of the log-odds.
        max_usable_range_m: longer returns become free-space-only rays of this length.
        no_return_clear_m: length of free space cleared by a "no return" beam (0 = none).
        margin_m: empty border added around the observed area.
        occupied_thresh, free_thresh: probability thresholds of the output map (map_server's).
        min_hits: an occupied cell needs at least this many end points (removes single spurious hits).
        obstacle_thickness_m: α of PR table 9.2: a return clears the cells it passes only up to α/2 before
            its end point (the cells a beam enters farther along are left as they are). 0 (the default)
            clears every cell up to the end cell.
    """

    resolution_m: float = 0.05
    l_occ: float = 0.85
    l_free: float = 0.4
    l_min: float = -4.0
    l_max: float = 4.0
    max_usable_range_m: float = 30.0
    no_return_clear_m: float = 0.0
    margin_m: float = 1.0
    occupied_thresh: float = 0.65
    free_thresh: float = 0.196
    min_hits: int = 1
    obstacle_thickness_m: float = 0.0

    def __post_init__(self):
        if not (math.isfinite(self.resolution_m) and self.resolution_m > 0):
            raise ConfigError(f"MapBuildParams.resolution_m must be > 0, got {self.resolution_m}")
        if not (self.l_occ > 0 and self.l_free > 0 and self.l_min < 0 < self.l_max):
            raise ConfigError("MapBuildParams: need l_occ > 0, l_free > 0 and l_min < 0 < l_max")
        if not (math.isfinite(self.obstacle_thickness_m) and self.obstacle_thickness_m >= 0):
            raise ConfigError(f"MapBuildParams.obstacle_thickness_m must be finite and >= 0, got "
                              f"{self.obstacle_thickness_m}")
        if not self.max_usable_range_m > 0:
            raise ConfigError(f"MapBuildParams.max_usable_range_m must be > 0, got {self.max_usable_range_m}")
        if not 0 <= self.free_thresh < self.occupied_thresh <= 1:
            raise ConfigError("MapBuildParams: need 0 <= free_thresh < occupied_thresh <= 1")


@nb.njit(cache=True)
def integrate_rays(ox, oy, ang, rng, hit, logodds, hits, l_occ, l_free, l_min, l_max, margin=0.0):
    """Log-odds update of rays (R,) in cell units, in place (Probabilistic Robotics table 9.2).

    Each ray from (ox, oy) along ``ang`` (rad) with length ``rng`` (cells) walks the grid
    (:func:`hybridloc.raycast.walk_step`): every cell it passes before its end cell gets ``-l_free``
    (clamped at l_min), except, on a ray with ``hit`` set, the cells it enters farther than
    ``rng - margin`` (cells; α/2 of the book); where ``hit`` (R,) is set, the end cell gets ``+l_occ``
    (clamped at l_max) and one more count in ``hits``. logodds (H, W) float32, hits (H, W) int32; cells
    off the grid are skipped.
    """
    H, W = logodds.shape
    for k in range(ox.shape[0]):
        x, y = ox[k], oy[k]
        dx, dy = math.cos(ang[k]), math.sin(ang[k])
        t_end = rng[k]
        t_clear = t_end - margin if hit[k] else t_end
        ex, ey = int(math.floor(x + dx * t_end)), int(math.floor(y + dy * t_end))
        w = walk_start(x, y, dx, dy, 0.0)
        for _ in range(abs(ex - w.ix) + abs(ey - w.iy) + 2):
            if w.ix == ex and w.iy == ey:
                break
            if 0 <= w.ix < W and 0 <= w.iy < H:
                v = logodds[w.iy, w.ix] - l_free
                logodds[w.iy, w.ix] = v if v > l_min else l_min
            w, t, _ = walk_step(w)
            if t > t_clear:
                break
        if hit[k] and 0 <= ex < W and 0 <= ey < H:
            v = logodds[ey, ex] + l_occ
            logodds[ey, ex] = v if v < l_max else l_max
            hits[ey, ex] += 1


def integrate_rays_reference(ox, oy, ang, rng, hit, logodds, hits, l_occ, l_free, l_min, l_max,
                             margin=0.0) -> None:
    """NumPy reference of :func:`integrate_rays` (same arguments, same in-place result)."""
    H, W = logodds.shape
    for k in range(len(ox)):
        x, y, t_end = float(ox[k]), float(oy[k]), float(rng[k])
        dx, dy = math.cos(ang[k]), math.sin(ang[k])
        ex, ey = math.floor(x + dx * t_end), math.floor(y + dy * t_end)
        t_in, ix, iy, _ = walk_reference(x, y, dx, dy, 0.0, t_end)
        n = min(ix.size, abs(ex - ix[0]) + abs(ey - iy[0]) + 2)
        t_in, ix, iy = t_in[:n], ix[:n], iy[:n]
        if hit[k] and margin > 0:
            keep = t_in <= t_end - margin
            keep[0] = True  # the cell the ray starts in is entered at t = 0
            ix, iy = ix[keep], iy[keep]
        at_end = (ix == ex) & (iy == ey)
        if at_end.any():
            ix, iy = ix[:np.argmax(at_end)], iy[:np.argmax(at_end)]
        on = (ix >= 0) & (ix < W) & (iy >= 0) & (iy < H)
        logodds[iy[on], ix[on]] = np.maximum(logodds[iy[on], ix[on]].astype(np.float64) - l_free, l_min)
        if hit[k] and 0 <= ex < W and 0 <= ey < H:
            logodds[ey, ex] = min(float(logodds[ey, ex]) + l_occ, l_max)
            hits[ey, ex] += 1


def integrate_scans(logodds, hits, origin_xy, resolution_m, poses, ranges, lidar, params: MapBuildParams,
                    chunk: int = 2000, progress: bool = False) -> None:
    """Add scans to log-odds (H, W) float32 and hit counts (H, W) int32 grids in place.

    Args:
        origin_xy: (2,) world position of the lower-left corner of cell (0, 0) (m).
        poses: (N, 3) robot poses (the lidar mount pose is applied here).
        ranges: (N, B) ranges (m); "no return" per the LidarSpec.
        lidar: :class:`~hybridloc.sensors.LidarSpec`.
    """
    from hybridloc.geometry import compose
    from hybridloc.sensors import valid_returns

    p = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    r = np.asarray(ranges, dtype=np.float64)
    if r.ndim != 2 or r.shape != (p.shape[0], lidar.num_beams):
        raise InputError(f"integrate_scans: ranges must be ({p.shape[0]}, {lidar.num_beams}), got {r.shape}")
    sensor = compose(p, np.asarray(lidar.mount_pose))
    angles = lidar.angles
    it = range(0, p.shape[0], chunk)
    if progress:
        from tqdm import tqdm

        it = tqdm(it, desc="map build", unit="chunk")
    for s in it:
        sp, rr = sensor[s:s + chunk], r[s:s + chunk]
        valid = valid_returns(rr, lidar.range_min_m, lidar.range_max_m)
        far = valid & (rr > params.max_usable_range_m)
        hit = valid & ~far
        length = np.where(hit, rr, np.where(far, params.max_usable_range_m, params.no_return_clear_m))
        use = hit | far | (~valid & (params.no_return_clear_m > 0))
        ang = sp[:, 2:3] + angles[None, :]
        ox = np.broadcast_to(sp[:, 0:1], rr.shape)[use]
        oy = np.broadcast_to(sp[:, 1:2], rr.shape)[use]
        g = (np.stack([ox, oy], -1) - np.asarray(origin_xy)) / resolution_m
        integrate_rays(np.ascontiguousarray(g[:, 0]), np.ascontiguousarray(g[:, 1]), np.ascontiguousarray(ang[use]),
                       np.ascontiguousarray(length[use] / resolution_m), np.ascontiguousarray(hit[use]),
                       logodds, hits, params.l_occ, params.l_free, params.l_min, params.l_max,
                       0.5 * params.obstacle_thickness_m / resolution_m)


def logodds_to_grid(logodds, hits, origin_xy, params: MapBuildParams, source: str | None = None):
    """Threshold log-odds into an :class:`~hybridloc.grid.OccupancyGrid` (0 free, 100 occupied, -1 unknown)."""
    from hybridloc.grid import OccupancyGrid

    prob = 1.0 - 1.0 / (1.0 + np.exp(logodds.astype(np.float64)))
    data = np.full(logodds.shape, -1, dtype=np.int16)
    observed = logodds != 0
    data[observed & (prob < params.free_thresh)] = 0
    data[observed & (prob > params.occupied_thresh) & (hits >= params.min_hits)] = 100
    return OccupancyGrid(data, params.resolution_m, (float(origin_xy[0]), float(origin_xy[1]), 0.0),
                         occupied_thresh=params.occupied_thresh, free_thresh=params.free_thresh, source=source)


def build_map(poses, ranges, lidar, params: MapBuildParams | None = None, progress: bool = False):
    """Build an occupancy grid from scans (N, B) taken at known robot poses (N, 3).

    The map covers the sensor positions and every used beam end point plus ``params.margin_m``;
    its origin is snapped to a multiple of the resolution.

    Returns:
        :class:`~hybridloc.grid.OccupancyGrid`.
    """
    from hybridloc.geometry import compose
    from hybridloc.sensors import valid_returns

    params = params or MapBuildParams()
    p = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    r = np.asarray(ranges, dtype=np.float64)
    if p.shape[0] == 0:
        raise InputError("build_map: no scans")
    if not np.all(np.isfinite(p)):
        raise InputError("build_map: poses must be finite")
    sensor = compose(p, np.asarray(lidar.mount_pose))
    valid = valid_returns(r, lidar.range_min_m, lidar.range_max_m)
    reach = np.where(valid, np.minimum(r, params.max_usable_range_m), params.no_return_clear_m)
    ang = sensor[:, 2:3] + lidar.angles[None, :]
    ex = sensor[:, 0:1] + np.cos(ang) * reach
    ey = sensor[:, 1:2] + np.sin(ang) * reach
    xs = np.concatenate([sensor[:, 0], ex.ravel()])
    ys = np.concatenate([sensor[:, 1], ey.ravel()])
    res = params.resolution_m
    x0 = math.floor((xs.min() - params.margin_m) / res) * res
    y0 = math.floor((ys.min() - params.margin_m) / res) * res
    W = int(math.ceil((xs.max() + params.margin_m - x0) / res))
    H = int(math.ceil((ys.max() + params.margin_m - y0) / res))
    if W * H > 50_000_000:
        raise InputError(f"build_map: the map would be {W} x {H} cells; raise resolution_m or lower "
                         "max_usable_range_m")
    logodds = np.zeros((H, W), dtype=np.float32)
    hits = np.zeros((H, W), dtype=np.int32)
    integrate_scans(logodds, hits, (x0, y0), res, p, r, lidar, params, progress=progress)
    return logodds_to_grid(logodds, hits, (x0, y0), params)
