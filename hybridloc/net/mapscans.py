"""Scans rendered from a map alone, with a sensor model randomized toward real lasers (no torch).

A user who deploys in a new building has the occupancy grid MCL uses and the spec of the robot's laser;
:func:`render_map_scans` turns the two into training samples for the scan network
(``hybridloc train --map``, :mod:`hybridloc.net.maptrain`). Poses are drawn uniformly over the map's
free space (heading uniform), scans are ray-cast from the sensor, and each scan gets its own draw of
what makes a real scan differ from the map (:class:`SensorRandomization`):

* **people and clutter** not in the map: 0..``max_people`` circles of radius ``person_radius_m``
  (:func:`map_scan_batch`, as in every map-rendered batch), and 0..``clutter_max`` short runs of 1-3
  beams cut short at a uniform fraction of their range (chairs, table legs, open doors);
* **range noise**: Gaussian, its std drawn per scan uniformly in ``range_noise_m`` (a reading pushed to
  ``range_min_m`` or below is a no-return, as the Scan contract says);
* **dropouts / no-returns** (glass, black surfaces, grazing walls): a share uniform in
  ``[0, dropout_max]`` of the beams becomes a no-return (``+inf``); every beam at or beyond the target
  sensor's ``range_max_m`` is a no-return as well;
* **mount and heading offsets**: the scan is the one of a sensor at ``mount ⊕ δ`` with
  δ ~ N(0, diag(``mount_xy_std_m``², ``mount_xy_std_m``², ``mount_yaw_std_rad``²)), while the label
  stays the robot pose under the nominal mount: a calibration the network must not depend on;
* **beam count and field of view** of the target sensor: the spec's own (``LidarSpec``).

Every draw comes from the caller's generator: same seed, same scans. The draws are made in this order:
the poses and people of :func:`map_scan_batch` (again for the samples whose sensor, ``mount_pose`` ahead
of the robot, lies in an obstacle), then per-scan mount offsets (n, 3), noise std (n,),
noise (n, B), dropout share (n,), dropout uniforms (n, B), clutter counts (n,) and, per clutter run,
its first beam, length and range fraction.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from hybridloc.errors import ConfigError, MapError
from hybridloc.sensors import LidarSpec

__all__ = ["SensorRandomization", "map_scan_batch", "render_map_scans"]

_REDRAWS = 20


@dataclass(frozen=True)
class SensorRandomization:
    """How much each rendered scan differs from the map (see the module docstring).

    Attributes:
        range_noise_m: (lo, hi) interval of the per-scan Gaussian range-noise std (m).
        dropout_max: each scan loses a share uniform in [0, dropout_max] of its beams (no-returns).
        max_people: up to this many person-sized circles per scan; person_radius_m: their radius (m).
        clutter_max: up to this many short runs (1-3 beams) of unmapped clutter per scan.
        mount_xy_std_m, mount_yaw_std_rad: std of the sensor's mounting offset per scan (m, rad).
        clearance_m: rendered robot poses keep at least this distance from obstacles (m).
    """

    range_noise_m: tuple[float, float] = (0.005, 0.03)
    dropout_max: float = 0.1
    max_people: int = 3
    person_radius_m: float = 0.25
    clutter_max: int = 4
    mount_xy_std_m: float = 0.03
    mount_yaw_std_rad: float = math.radians(1.5)
    clearance_m: float = 0.2

    def __post_init__(self):
        lo, hi = (float(v) for v in self.range_noise_m)
        if not (0.0 <= lo <= hi and math.isfinite(hi)):
            raise ConfigError(f"randomization.range_noise_m must be 0 <= lo <= hi, got {self.range_noise_m}")
        object.__setattr__(self, "range_noise_m", (lo, hi))
        if not 0.0 <= self.dropout_max < 1.0:
            raise ConfigError(f"randomization.dropout_max must be in [0, 1), got {self.dropout_max}")
        for name in ("max_people", "clutter_max"):
            if int(getattr(self, name)) < 0:
                raise ConfigError(f"randomization.{name} must be >= 0, got {getattr(self, name)}")
        for name in ("person_radius_m", "mount_xy_std_m", "mount_yaw_std_rad", "clearance_m"):
            v = float(getattr(self, name))
            if not (math.isfinite(v) and v >= 0):
                raise ConfigError(f"randomization.{name} must be finite and >= 0, got {v}")

    def to_dict(self) -> dict:
        d = asdict(self)
        d["range_noise_m"] = list(self.range_noise_m)
        return d

    @classmethod
    def from_dict(cls, d: dict | None) -> SensorRandomization:
        d = dict(d or {})
        unknown = set(d) - set(cls.__dataclass_fields__)
        if unknown:
            raise ConfigError(f"randomization: unknown field(s) {sorted(unknown)}")
        if "range_noise_m" in d:
            d["range_noise_m"] = tuple(d["range_noise_m"])
        return cls(**d)


def map_scan_batch(grid, n: int, lidar: LidarSpec, rng: np.random.Generator, clearance_m: float = 0.2,
                   max_people: int = 3, person_radius_m: float = 0.25) -> tuple[np.ndarray, np.ndarray]:
    """``n`` map-rendered training samples: poses (n, 3) uniform over the free space of ``grid`` at least
    ``clearance_m`` from obstacles (heading uniform), and their noise-free scans (n, B) float32 in m
    (+inf = no return within range_max) ray-cast from the sensor pose (robot pose ⊕ mount_pose).

    Each scan gets 0..``max_people`` circular occluders of radius ``person_radius_m`` at a random
    bearing and a range uniform in [0.5 m, min(6 m, the wall behind)], cast with the simulator's
    people kernel (the beams they cross end on the circle), like the people of the simulated and
    real logs.
    """
    from hybridloc.geometry import compose
    from hybridloc.sim.lidar import people_ranges

    poses = grid.sample_free_poses(int(n), rng, clearance_m=clearance_m)
    sensor = compose(poses, np.asarray(lidar.mount_pose, dtype=np.float64))
    ang = np.ascontiguousarray(lidar.angles, dtype=np.float64)
    r = grid.raycast_poses(sensor, ang, lidar.range_max_m)
    r[r >= lidar.range_max_m] = np.inf
    radius = np.array([person_radius_m])
    for i in range(int(n)):
        for _ in range(int(rng.integers(0, max_people + 1))):
            c = int(rng.integers(0, ang.shape[0]))
            hi = min(6.0, (r[i, c] if np.isfinite(r[i, c]) else lidar.range_max_m) - person_radius_m)
            if hi <= 0.5:
                continue
            d, a = float(rng.uniform(0.5, hi)), sensor[i, 2] + ang[c]
            centre = np.array([[sensor[i, 0] + d * np.cos(a), sensor[i, 1] + d * np.sin(a)]])
            people_ranges(float(sensor[i, 0]), float(sensor[i, 1]), float(sensor[i, 2]), ang, centre, radius, r[i])
    return poses, r.astype(np.float32)


def render_map_scans(grid, n: int, lidar: LidarSpec, rng: np.random.Generator,
                     rnd: SensorRandomization | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``n`` training samples rendered from ``grid`` for the sensor ``lidar``, randomized by ``rnd``.

    Returns:
        poses: (n, 3) float64 robot poses (m, m, rad) under the nominal ``lidar.mount_pose`` (the labels);
        ranges: (n, B) float32 scans (m), ``+inf`` for a no-return, B = ``lidar.num_beams``.

    MapError naming the map when it has no free cell ``rnd.clearance_m`` from an obstacle (from
    :meth:`~hybridloc.grid.OccupancyGrid.sample_free_poses`).
    """
    from hybridloc.geometry import compose, inverse

    rnd = SensorRandomization() if rnd is None else rnd
    n = int(n)
    if n < 1:
        raise ConfigError(f"render_map_scans: n must be >= 1, got {n}")
    p0, r = map_scan_batch(grid, n, lidar, rng, rnd.clearance_m, rnd.max_people, rnd.person_radius_m)
    mount = np.asarray(lidar.mount_pose, dtype=np.float64)
    for _ in range(_REDRAWS):  # a sensor far out on its mount can sit inside a wall: draw those samples again
        bad = np.nonzero(~grid.is_free(compose(p0, mount)[:, :2]))[0]
        if bad.size == 0:
            break
        p0[bad], r[bad] = map_scan_batch(grid, bad.size, lidar, rng, rnd.clearance_m, rnd.max_people,
                                         rnd.person_radius_m)
    else:
        raise MapError(f"{grid.source or 'map'}: the sensor (mount {tuple(lidar.mount_pose)}) keeps landing in an "
                       f"obstacle; is the mount pose in metres, and the clearance ({rnd.clearance_m} m) large enough?")
    b = r.shape[1]
    # the scans are those of a sensor at mount ⊕ δ: relabel the robot pose p = p0 ⊕ mount ⊖ (mount ⊕ δ)
    delta = rng.standard_normal((n, 3)) * np.array([rnd.mount_xy_std_m, rnd.mount_xy_std_m, rnd.mount_yaw_std_rad])
    poses = compose(compose(p0, mount), inverse(compose(np.broadcast_to(mount, (n, 3)), delta)))
    lo, hi = rnd.range_noise_m
    std = lo + (hi - lo) * rng.random(n)
    noise = rng.standard_normal((n, b)) * std[:, None]
    finite = np.isfinite(r)
    r = np.where(finite, r + noise.astype(np.float32), r)
    drop = rng.random(n) * rnd.dropout_max
    r[rng.random((n, b)) < drop[:, None]] = np.inf
    counts = rng.integers(0, rnd.clutter_max + 1, size=n)
    for i in np.nonzero(counts)[0]:
        for _ in range(int(counts[i])):
            c0 = int(rng.integers(0, b))
            length = int(rng.integers(1, 4))
            frac = float(rng.uniform(0.1, 0.9))
            cols = np.arange(c0, min(b, c0 + length))
            base = np.where(np.isfinite(r[i, cols]), r[i, cols], np.float32(min(lidar.range_max_m, 6.0)))
            r[i, cols] = base * np.float32(frac)
    r[(r >= lidar.range_max_m) | (r <= lidar.range_min_m)] = np.inf  # the Scan contract's no-returns
    return poses, r.astype(np.float32, copy=False)
