"""A log cut in time into a train / val / test dataset folder: a joined real log (:func:`write_real_dataset`) or
any sequence (:func:`split_sequence`, ``hybridloc split``)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from hybridloc.datasets.intel import RealLog
from hybridloc.errors import InputError
from hybridloc.formats.sequence import Dataset, write_dataset_split, write_sequence

__all__ = ["write_real_dataset", "split_sequence", "time_cuts"]


def time_cuts(n: int, fractions) -> np.ndarray:
    """Frame boundaries (4,) of a cut of ``n`` frames into consecutive train / val / test blocks of the given
    ``fractions`` (3 numbers >= 0 summing to 1; InputError otherwise)."""
    fr = [float(f) for f in fractions]
    if len(fr) != 3 or min(fr) < 0 or not math.isclose(sum(fr), 1.0, abs_tol=1e-9):
        raise InputError(f"fractions must be 3 numbers >= 0 summing to 1, got {list(fractions)}")
    return np.round(np.cumsum([0.0, *fr]) * int(n)).astype(int)


def split_sequence(seq_path, out_dir, fractions=(0.6, 0.15, 0.25), map_yaml=None, name: str | None = None) -> Dataset:
    """Cut a sequence in time into ``<name>_train``, ``<name>_val``, ``<name>_test`` (consecutive blocks of the
    given fractions) and write them with ``split.yaml`` into ``out_dir``: the protocol of the real-log
    experiments (fit on the first part of a log, score on its last part). Every array is carried (ranges,
    odometry, ground truth, images, per-frame start angles); ``map_yaml`` (default: the sequence's map) goes
    into each header. Returns the :class:`~hybridloc.formats.sequence.Dataset`.
    """
    from hybridloc.formats.sequence import SequenceReader

    src = SequenceReader(seq_path)
    cuts = time_cuts(len(src), fractions)
    out_dir = Path(out_dir)
    name = name or src.name
    mp = map_yaml if map_yaml is not None else src.map_path
    names = {}
    for k, split in enumerate(("train", "val", "test")):
        a, b = int(cuts[k]), int(cuts[k + 1])
        if b <= a:
            names[split] = []
            continue
        sl = slice(a, b)
        seq = f"{name}_{split}"
        meta = dict(src.meta or {}, split=split, source=str(Path(seq_path).resolve()), first_frame=a, last_frame=b - 1)
        write_sequence(out_dir / seq, src.lidar, src.camera, mp, src.times[sl], src.ranges[sl], src.odom[sl],
                       gt=None if src.gt is None else src.gt[sl], images=None if src.images is None else src.images[sl],
                       meta=meta, angle_min=None if src.angle_min is None else src.angle_min[sl])
        names[split] = [seq]
    write_dataset_split(out_dir, **names, meta={"source": str(Path(seq_path).resolve()),
                                                 "fractions": [float(f) for f in fractions]})
    return Dataset(out_dir)


def write_real_dataset(rl: RealLog, out_dir, map_yaml=None, fractions=(0.6, 0.15, 0.25), name: str = "intel",
                       inside_only: bool = True, camera=None, render_seed: int = 0, lighting_every: int = 500):
    """Split a joined log in time into train / val / test sequences and write a dataset folder.

    The log is cut into consecutive blocks (first ``fractions[0]`` of the frames train, then val,
    then test), each written as a sequence ``<name>_<split>`` with the dense ground truth, plus
    ``split.yaml``. With ``inside_only`` the frames extrapolated beyond the first/last key frame
    are left out.

    With a :class:`~hybridloc.sensors.CameraSpec` ``camera`` (needs ``map_yaml``), every frame gets
    an image rendered from the map at its ground-truth pose by the simulator's renderer
    (:class:`hybridloc.sim.camera.Renderer`, appearance generated from the map, a new random lighting
    every ``lighting_every`` frames and pixel noise, all from ``render_seed``): the real scans and
    odometry with synthetic images, for the fusion mode on real data.

    Returns the :class:`~hybridloc.formats.sequence.Dataset`.
    """
    idx = np.nonzero(rl.gt_inside)[0] if inside_only else np.arange(rl.stamps.shape[0])
    cuts = time_cuts(idx.shape[0], fractions)
    out_dir = Path(out_dir)
    renderer = None
    if camera is not None:
        if map_yaml is None:
            raise InputError("write_real_dataset: rendering images needs map_yaml")
        from hybridloc.sim.camera import CameraNoiseParams, Renderer, random_lighting
        from hybridloc.sim.worlds import load_world

        renderer = Renderer(load_world(str(map_yaml), seed=render_seed), camera)
        rng = np.random.default_rng(render_seed)
    names = {}
    for k, split in enumerate(("train", "val", "test")):
        sel = idx[cuts[k]:cuts[k + 1]]
        if sel.size == 0:
            names[split] = []
            continue
        seq = f"{name}_{split}"
        images = None
        meta = dict(rl.meta, split=split, first_scan=int(sel[0]), last_scan=int(sel[-1]))
        if renderer is not None:
            noise = CameraNoiseParams()
            images = np.empty((sel.size, *camera.shape), np.uint8)
            for j, i in enumerate(sel):
                if j % max(1, int(lighting_every)) == 0:
                    light = random_lighting(rng)
                images[j] = renderer.render(rl.gt[i], light, noise=noise, rng=rng)
            meta["images"] = f"rendered from {map_yaml} at the ground-truth poses (render_seed {render_seed})"
        write_sequence(out_dir / seq, rl.lidar, camera, map_yaml, rl.stamps[sel], rl.ranges[sel], rl.odom[sel],
                       gt=rl.gt[sel], images=images, meta=meta)
        names[split] = [seq]
    write_dataset_split(out_dir, **names, meta={"source": rl.meta.get("bag", "real"), "fractions": list(fractions)})
    return Dataset(out_dir)
