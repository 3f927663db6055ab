"""Restarts: train the same configuration from several seeds and keep the one validation ranks best.

A small pose network's quality depends on its seed far more than on its last epochs. Hotel, K = 4
(configs/net/small_k4.yaml, 40 epochs each; top-mode median position error, T = 8, on the validation and
the held-out test split): seed 0 2.01 / 5.52 m, seed 1 1.25 / 2.18 m; the best validation AURC of the two
(1.855 and 1.510 m) ranks them as the test split does. Averaging one run's weights over its last epoch
(an exponential moving average) did not help: 5.95 m on the same walk. So ``hybridloc train --restarts N``
trains seeds ``seed … seed + N − 1`` into ``OUT/restarts/seed_<s>/``, compares their best validation
criterion (``train.select_by``, the figure each run's own best.pt was chosen by) and copies the winner's
files into ``OUT``; ``OUT/restarts.json`` lists every seed's figure. Nothing of the test split is read.
N restarts cost N trainings.
"""

from __future__ import annotations

import json
import logging
import math
import os
import shutil
from collections.abc import Callable, Sequence
from pathlib import Path

from hybridloc.errors import InputError
from hybridloc.io_utils import atomic_path, atomic_write_text

__all__ = ["train_restarts", "choose_restart"]

log = logging.getLogger(__name__)


def choose_restart(runs: Sequence[dict]) -> int:
    """Index of the run with the lowest ``criterion`` (None: the run never validated; the first of equals); 0 when
    none has one."""
    best, best_i = math.inf, 0
    for i, r in enumerate(runs):
        c = r["criterion"]
        if c is not None and c < best:
            best, best_i = c, i
    return best_i


def train_restarts(train_one: Callable[[Path, int], dict], out, seeds: Sequence[int], select_by: str) -> dict:
    """Run ``train_one(run_dir, seed)`` (a summary dict as :func:`hybridloc.net.train.train_arrays` returns) for
    every seed into ``out/restarts/seed_<seed>``, copy the files of the one with the lowest ``best_val_loss``
    (the ``select_by`` criterion) into ``out`` and write ``out/restarts.json``. Returns the winner's summary
    with ``restarts`` (every seed's figures) and ``seed`` added."""
    seeds = [int(s) for s in seeds]
    if not seeds or len(set(seeds)) != len(seeds):
        raise InputError(f"restarts: need distinct seeds, got {seeds}")
    out = Path(out)
    runs, results = [], []
    for s in seeds:
        d = out / "restarts" / f"seed_{s}"
        log.info("restart %d of %d: seed %d -> %s", len(runs) + 1, len(seeds), s, d)
        res = train_one(d, s)
        results.append(res)
        c = float(res["best_val_loss"])
        runs.append({"seed": s, "criterion": c if math.isfinite(c) else None, "best_epoch": int(res["best_epoch"]),
                     "epochs_run": int(res["epochs_run"]), "minutes": round(float(res["seconds"]) / 60, 2),
                     "folder": str(d.relative_to(out))})
    k = choose_restart(runs)
    if os.environ.get("RANK", "0") == "0":
        src = out / runs[k]["folder"]
        for f in sorted(p for p in src.iterdir() if p.is_file()):
            with atomic_path(out / f.name) as tmp:
                shutil.copyfile(f, tmp)
        atomic_write_text(out / "restarts.json", json.dumps(
            {"select_by": select_by, "chosen_seed": runs[k]["seed"], "runs": runs}, indent=2))
    return dict(results[k], restarts=runs, seed=runs[k]["seed"])
