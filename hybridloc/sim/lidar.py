"""Simulated 2D LiDAR: ray casting on the occupancy grid plus people, with a beam-model error mix.

Per beam (Probabilistic Robotics 6.3 error mix, RPLiDAR A1M8-like magnitudes):

* the true range r* comes from :meth:`OccupancyGrid.raycast_poses` (the grid walk of
  :mod:`hybridloc.raycast`; its serial kernel for one pose) from the sensor pose (robot pose ⊕
  ``LidarSpec.mount_pose``), shortened where a person (a circle) is nearer (:func:`people_ranges`);
* Gaussian range noise with std ``sigma_m + sigma_rel * r*`` (σ_hit);
* a dropped return (NaN) with probability ``p_dropout + p_dropout_far * r*/range_max``;
* a spurious maximum-range reading (exactly ``range_max``, i.e. "no return") with ``p_max``;
* a uniform random reading in (range_min, range_max) with ``p_rand`` (z_rand);
* nothing within ``range_max`` -> ``+inf`` (no return, as ROS REP 117).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba as nb
import numpy as np

from hybridloc.errors import ConfigError
from hybridloc.geometry import compose
from hybridloc.sensors import LidarSpec

__all__ = ["LidarNoiseParams", "simulate_scan", "true_ranges", "people_ranges", "people_ranges_reference"]


@dataclass(frozen=True)
class LidarNoiseParams:
    """Error model of the simulated LiDAR.

    Attributes:
        sigma_m: range noise std at zero range (m) — σ_hit's constant part.
        sigma_rel: extra noise std per metre of range (m/m) — σ_hit grows with range.
        p_dropout: probability of a dropped return (NaN) at zero range.
        p_dropout_far: extra dropout probability at range_max (linear in range).
        p_max: probability of a spurious maximum-range reading (z_max).
        p_rand: probability of a uniform random reading (z_rand).
    """

    sigma_m: float = 0.01
    sigma_rel: float = 0.005
    p_dropout: float = 0.01
    p_dropout_far: float = 0.05
    p_max: float = 0.005
    p_rand: float = 0.002

    def __post_init__(self):
        for k in ("sigma_m", "sigma_rel"):
            v = getattr(self, k)
            if not (np.isfinite(v) and v >= 0):
                raise ConfigError(f"lidar_noise.{k} must be >= 0, got {v}")
        for k in ("p_dropout", "p_dropout_far", "p_max", "p_rand"):
            v = getattr(self, k)
            if not (np.isfinite(v) and 0 <= v <= 1):
                raise ConfigError(f"lidar_noise.{k} must be a probability in [0, 1], got {v}")
        if self.p_dropout + self.p_dropout_far + self.p_max + self.p_rand > 1:
            raise ConfigError("lidar_noise: p_dropout + p_dropout_far + p_max + p_rand must not exceed 1")


@nb.njit(cache=True)
def people_ranges(sx, sy, sth, beams, p_xy, p_r, ranges):
    """Shorten ranges (B,) in place where beams from the sensor pose hit circles p_xy (P, 2), p_r (P,).

    A circle containing the sensor is ignored.
    """
    P = p_xy.shape[0]
    B = beams.shape[0]
    for p in range(P):
        ocx = sx - p_xy[p, 0]
        ocy = sy - p_xy[p, 1]
        cc = ocx * ocx + ocy * ocy - p_r[p] * p_r[p]
        if cc <= 0.0:
            continue
        dist = math.sqrt(ocx * ocx + ocy * ocy)
        for j in range(B):
            a = sth + beams[j]
            dx = math.cos(a)
            dy = math.sin(a)
            bb = ocx * dx + ocy * dy
            if bb >= 0.0:
                continue
            disc = bb * bb - cc
            if disc <= 0.0:
                continue
            t0 = -bb - math.sqrt(disc)
            if t0 < ranges[j] and t0 <= dist:
                ranges[j] = t0


def people_ranges_reference(sx, sy, sth, beams, p_xy, p_r, ranges) -> None:
    """NumPy reference of :func:`people_ranges` (same arguments, same in-place result)."""
    angles = sth + np.asarray(beams, dtype=np.float64)
    dx = np.array([math.cos(a) for a in angles])  # math.cos, as the kernel (np.cos may differ by an ulp)
    dy = np.array([math.sin(a) for a in angles])
    for (px, py), r in zip(np.asarray(p_xy, dtype=np.float64), np.asarray(p_r, dtype=np.float64)):
        ocx, ocy = sx - px, sy - py
        cc = ocx * ocx + ocy * ocy - r * r
        if cc <= 0.0:
            continue
        bb = ocx * dx + ocy * dy
        disc = bb * bb - cc
        with np.errstate(invalid="ignore"):
            t0 = -bb - np.sqrt(disc)
        nearer = (bb < 0.0) & (disc > 0.0) & (t0 < ranges) & (t0 <= math.sqrt(ocx * ocx + ocy * ocy))
        ranges[nearer] = t0[nearer]


def true_ranges(grid, pose, spec: LidarSpec, people_xy=None, people_r=None) -> np.ndarray:
    """Noise-free ranges (B,) float64 from robot pose (3,): walls, obstacles and people; +inf = nothing in range."""
    sensor = compose(np.asarray(pose, dtype=np.float64), np.asarray(spec.mount_pose))
    beams = spec.angles
    r = grid.raycast_poses(sensor, beams, float(spec.range_max_m))[0]  # one pose: the serial kernel
    if people_xy is not None and len(people_xy):
        people_ranges(float(sensor[0]), float(sensor[1]), float(sensor[2]), beams,
                      np.ascontiguousarray(people_xy, dtype=np.float64),
                      np.ascontiguousarray(people_r, dtype=np.float64), r)
    r[r >= spec.range_max_m] = np.inf
    return r


def simulate_scan(grid, pose, spec: LidarSpec, noise: LidarNoiseParams, rng: np.random.Generator,
                  people_xy=None, people_r=None) -> np.ndarray:
    """One simulated scan (B,) float32 at robot pose (3,) with the error mix above."""
    r = true_ranges(grid, pose, spec, people_xy, people_r)
    B = r.shape[0]
    hit = np.isfinite(r)
    out = r.copy()
    sig = noise.sigma_m + noise.sigma_rel * np.where(hit, r, 0.0)
    out[hit] += rng.standard_normal(B)[hit] * sig[hit]
    u = rng.random(B)
    p_drop = noise.p_dropout + noise.p_dropout_far * np.where(hit, r, spec.range_max_m) / spec.range_max_m
    c1 = p_drop
    c2 = c1 + noise.p_max
    c3 = c2 + noise.p_rand
    rand_vals = rng.uniform(spec.range_min_m, spec.range_max_m, B)
    out = np.where(u < c1, np.nan, out)
    out = np.where((u >= c1) & (u < c2), spec.range_max_m, out)
    out = np.where((u >= c2) & (u < c3), rand_vals, out)
    # noise can push a near hit below range_min: that is a no-return, as a real sensor reports
    return out.astype(np.float32)
