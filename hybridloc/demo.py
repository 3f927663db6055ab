"""The built-in demo: ``hybridloc replay --sequence demo``.

Needs no data and no training. It uses the shipped restaurant map (``maps/restaurant.yaml``) and the
shipped ``small`` network (``models/restaurant_small``, produced by the ``hybridloc train`` command
recorded in its ``README.md``), simulates a one-minute demo sequence in the restaurant (a trajectory
the network never saw), replays it with the hybrid method while teleporting the robot three times,
prints a short summary and the report folder with its figures.
"""

from __future__ import annotations

import time
from pathlib import Path

from hybridloc.errors import ConfigError

__all__ = ["run_demo", "shipped_model", "DEMO_FRAMES"]

DEMO_FRAMES = 480  # 60 s at the LiDAR's 8 Hz
_REPO = Path(__file__).resolve().parent.parent


def shipped_model() -> Path:
    """Folder of the shipped demo network (a run folder: config.yaml, best.pt, gate.json)."""
    for cand in (_REPO / "models" / "restaurant_small", Path(__file__).resolve().parent / "data" / "restaurant_small"):
        if (cand / "best.pt").is_file():
            return cand
    raise ConfigError("the shipped demo model models/restaurant_small/best.pt is missing; reinstall from a clone "
                      "of the repository or train one (see models/restaurant_small/README.md)")


def demo_sequence(out_dir: Path, seed: int = 0, frames: int = DEMO_FRAMES, progress: bool = True) -> Path:
    """Simulate (once) the demo sequence into ``out_dir`` and return its path."""
    from hybridloc.formats import SequenceReader, is_sequence_dir
    from hybridloc.sim.recorder import SequencePlan, SimParams, simulate_sequence
    from hybridloc.sim.worlds import load_world, maps_dir

    path = out_dir / f"demo_restaurant_seed{seed}"
    if is_sequence_dir(path) and len(SequenceReader(path)) == frames:
        return path
    world = load_world("restaurant")
    plan = SequencePlan(path.name, "test", 900 + seed, frames, "loop")
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=frames, desc="simulate demo", unit="frame", leave=False)
    simulate_sequence(world, path, plan, SimParams(), seed, map_yaml=maps_dir() / "restaurant.yaml",
                      progress=bar.update if bar else None)
    if bar:
        bar.close()
    return path


def run_demo(out=None, seed: int = 0, kidnaps: int = 3, progress: bool = True) -> int:
    """Simulate, replay with the hybrid method and kidnaps, print the summary; returns 0."""
    from hybridloc.eval.replay_job import replay

    t0 = time.perf_counter()
    out = Path(out or "reports/demo")
    model = shipped_model()
    seq = demo_sequence(out / "data", seed=seed, progress=progress)
    res = replay(seq, out, method="hybrid", model=model, kidnaps=kidnaps, seed=seed, progress=progress)
    print("hybridloc demo: restaurant, shipped small network, hybrid method, "
          f"{kidnaps} kidnaps ({time.perf_counter() - t0:.0f} s)")
    print(res.summary_text())
    print(f"report: {out.resolve()}  (trajectory.png, errors.png, metrics.json, estimate.tum, groundtruth.tum)")
    return 0
