"""A joined real log cut in time into a train / val / test dataset folder (:func:`write_real_dataset`)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from hybridloc.datasets.intel import RealLog
from hybridloc.errors import InputError
from hybridloc.formats.sequence import Dataset, write_dataset_split, write_sequence

__all__ = ["write_real_dataset"]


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
    if len(fractions) != 3 or min(fractions) < 0 or not math.isclose(sum(fractions), 1.0, abs_tol=1e-9):
        raise InputError(f"write_real_dataset: fractions must be 3 numbers >= 0 summing to 1, got {fractions}")
    out_dir = Path(out_dir)
    renderer = None
    if camera is not None:
        if map_yaml is None:
            raise InputError("write_real_dataset: rendering images needs map_yaml")
        from hybridloc.sim.camera import CameraNoiseParams, Renderer, random_lighting
        from hybridloc.sim.worlds import load_world

        renderer = Renderer(load_world(str(map_yaml), seed=render_seed), camera)
        rng = np.random.default_rng(render_seed)
    idx = np.nonzero(rl.gt_inside)[0] if inside_only else np.arange(rl.stamps.shape[0])
    cuts = np.round(np.cumsum([0.0, *fractions]) * idx.shape[0]).astype(int)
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
