"""Map-rendered samples as the network's frames, and a map-only run's held-out validation scans rendered again.

:mod:`hybridloc.net.maptrain` trains from them; :mod:`hybridloc.net.train` scores a fine-tuning of a map-only run on
that run's validation scans (:func:`map_validation`). Both import this module, neither the other.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

import numpy as np

from hybridloc.errors import ConfigError
from hybridloc.net.data import FrameArrays
from hybridloc.net.mapscans import SensorRandomization, render_map_scans
from hybridloc.sensors import LidarSpec

__all__ = ["map_draws", "map_frames", "map_validation"]

log = logging.getLogger(__name__)


def map_frames(grid, n: int, lidar: LidarSpec, rng: np.random.Generator, rnd: SensorRandomization,
               map_path=None, name: str = "map") -> FrameArrays:
    """``n`` rendered samples as the network's in-memory frames (no images)."""
    poses, ranges = render_map_scans(grid, n, lidar, rng, rnd)
    return FrameArrays(images=None, ranges=ranges, poses=poses, seq=np.zeros(n, dtype=np.int64), names=[name],
                       lidar=lidar, camera=None, map_path=map_path)


def map_draws(seed: int) -> tuple[np.random.Generator, np.random.Generator]:
    """The generators of a map-only run's training pool and of its held-out validation scans."""
    ss = np.random.SeedSequence([int(seed), 0x6D6170])  # 'map'
    r_train, r_val = (np.random.default_rng(s) for s in ss.spawn(2))
    return r_train, r_val


def map_validation(run_dir) -> tuple[FrameArrays, SensorRandomization] | None:
    """A map-only run's held-out validation scans, rendered again from its ``maponly.json`` (the same map, LiDAR,
    randomization, count and draw as in its training), and its sensor randomization; None when the run was not
    trained from a map (no ``maponly.json``) or its map file is gone (a warning)."""
    from hybridloc.grid import load_map

    p = Path(run_dir) / "maponly.json"
    if not p.is_file():
        return None
    try:
        doc = json.loads(p.read_text())
        mp, lidar = Path(doc["map"]), LidarSpec.from_dict(doc["lidar"])
        rnd = SensorRandomization.from_dict(doc.get("randomization"))
        n_val, seed = int(doc["n_val"]), int(doc["seed"])
    except (KeyError, TypeError, ValueError) as e:
        raise ConfigError(f"{p}: not a map-only run record ({e})") from e
    if not mp.is_file():
        log.warning("%s names the map %s, which is not there: no map validation", p, mp)
        return None
    return map_frames(load_map(mp), n_val, lidar, map_draws(seed)[1], rnd, map_path=str(mp), name="map_val"), rnd
