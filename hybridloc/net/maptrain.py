"""Train the scan network from a map alone (``hybridloc train --map MAP.yaml [--lidar SPEC]``).

No recording and no ground truth: the training and validation samples are scans rendered on the map at
free-space poses by :func:`hybridloc.net.mapscans.render_map_scans`, with the target sensor's beam count,
field of view and range, and a sensor model randomized toward real lasers (people, clutter, noise,
no-returns, mount offsets). Training draws a fixed pool of ``n_train`` rendered samples and, in every
batch, ``train.map_share`` × batch_size fresh ones (rendered the same way), so the network never sees
the same randomization twice; validation (best epoch, uncertainty gate) uses ``n_val`` samples at
held-out poses rendered from an independent generator. The run folder is a normal run (``best.pt``,
``gate.json``, ...) plus ``maponly.json`` (map, LiDAR, randomization, sample counts). Fine-tune it on
the robot's own log labelled by MCL with ``hybridloc train --data LABELLED --init RUN``.

Scan mode only: a camera cannot be rendered from an occupancy grid without an appearance model.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

from hybridloc.errors import ConfigError, InputError
from hybridloc.io_utils import atomic_write_text
from hybridloc.net.mapsamples import map_draws, map_frames, map_validation
from hybridloc.net.mapscans import SensorRandomization
from hybridloc.net.params import NetParams
from hybridloc.sensors import LidarSpec

__all__ = ["load_lidar_spec", "map_frames", "map_validation", "train_from_map"]  # the two re-exported

log = logging.getLogger(__name__)


def load_lidar_spec(spec) -> LidarSpec:
    """The target LiDAR from ``spec``: None (the paper's RPLiDAR A1M8, ``LidarSpec()``), a sequence folder
    (its header's ``lidar``), or a YAML file with the LidarSpec fields (top level or under ``lidar:``).
    ConfigError naming the file when it holds no valid spec."""
    if spec is None:
        return LidarSpec()
    from hybridloc.config import load_params, read_yaml

    p = Path(spec)
    if p.is_dir():
        from hybridloc.formats.sequence import SequenceReader

        return SequenceReader(p).lidar
    if not p.is_file():
        raise ConfigError(f"--lidar {spec}: no such sequence folder or YAML file")
    doc = read_yaml(p)
    if isinstance(doc.get("lidar"), dict):
        doc = doc["lidar"]
    return load_params(LidarSpec, doc, f"{p} (LiDAR)")


def train_from_map(map_yaml, params: NetParams, out, lidar: LidarSpec | None = None,
                   randomization: SensorRandomization | None = None, n_train: int = 20000, n_val: int = 2000,
                   seed: int = 0, progress: bool = True) -> dict:
    """Train a scan network on ``map_yaml`` alone; writes the run folder ``out``; returns
    :func:`hybridloc.net.train.train_arrays`'s summary.

    Args:
        map_yaml: map_server YAML of the building.
        params: network parameters; ``model.mode`` must be 'scan'.
        lidar: the target sensor (beam count, field of view, range, mount); None: ``LidarSpec()``.
        randomization: the sensor randomization; None: :class:`SensorRandomization` defaults.
        n_train, n_val: sizes of the rendered training pool and of the held-out validation set.
        seed: seed of the rendering and of the training (weights, batches, dropout).
    """
    from hybridloc.grid import load_map
    from hybridloc.net.train import train_arrays

    if params.model.mode != "scan":
        raise ConfigError(f"train --map renders scans only: model.mode must be 'scan', got '{params.model.mode}'")
    if int(n_train) < params.train.batch_size or int(n_val) < 1:
        raise InputError(f"train --map: need n_train >= batch_size ({params.train.batch_size}) and n_val >= 1, "
                         f"got {n_train} and {n_val}")
    lidar = LidarSpec() if lidar is None else lidar
    rnd = SensorRandomization() if randomization is None else randomization
    grid = load_map(map_yaml)
    r_train, r_val = map_draws(seed)
    tr = map_frames(grid, n_train, lidar, r_train, rnd, map_path=str(map_yaml), name="map_train")
    va = map_frames(grid, n_val, lidar, r_val, rnd, map_path=str(map_yaml), name="map_val")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "maponly.json", json.dumps({
        "map": str(Path(map_yaml).resolve()), "lidar": lidar.to_dict(), "randomization": rnd.to_dict(),
        "n_train": int(n_train), "n_val": int(n_val), "map_share": params.train.map_share, "seed": int(seed)},
        indent=2))
    log.info("map-only training on %s: %d rendered training scans (+%g x batch fresh per batch), %d validation",
             map_yaml, n_train, params.train.map_share, n_val)
    return train_arrays(tr, va, params, out, seed=seed, progress=progress, grid=grid, randomization=rnd)
