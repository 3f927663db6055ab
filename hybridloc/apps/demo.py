"""The built-in demo: ``hybridloc replay --sequence demo``.

Needs no data and no training. It uses the shipped restaurant map (``maps/restaurant.yaml``) and the
shipped ``small`` network (``models/restaurant_small``, produced by the ``hybridloc train`` command
recorded in its ``README.md``), simulates a one-minute demo sequence in the restaurant (a trajectory
the network never saw), replays it with the hybrid method while teleporting the robot three times,
and returns a :class:`DemoReport` whose ``text`` is the short summary ``hybridloc replay --sequence demo``
prints (with the report folder and its figures).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

from hybridloc.errors import ConfigError

__all__ = ["run_demo", "DemoReport", "demo_sequence", "shipped_model", "DEMO_FRAMES"]

DEMO_FRAMES = 480  # 60 s at the LiDAR's 8 Hz


def shipped_model() -> Path:
    """Folder of the shipped demo network (a run folder: config.yaml, best.pt, gate.json)."""
    from hybridloc.resources import resource_path

    cand = resource_path("models", "restaurant_small", must_exist=False)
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


@dataclass
class DemoReport:
    """What :func:`run_demo` returns: the replay report (:class:`hybridloc.apps.replay.ReplayReport`),
    the wall time (s), the number of kidnaps, and ``text``, the lines ``hybridloc replay --sequence demo`` prints."""

    replay: object
    seconds: float
    kidnaps: int

    @property
    def text(self) -> str:
        out = self.replay.out
        return "\n".join([
            "hybridloc demo: restaurant, shipped small network, hybrid method, "
            f"{self.kidnaps} kidnaps ({self.seconds:.0f} s)",
            self.replay.summary_text(),
            f"report: {out.resolve()}  (trajectory.png, errors.png, metrics.json, estimate.tum, groundtruth.tum)"])


def run_demo(out=None, seed: int = 0, kidnaps: int = 3, progress: bool = True) -> DemoReport:
    """Simulate the demo sequence (once, into ``out``/data), replay it with the hybrid method and
    ``kidnaps`` kidnaps, and write the replay report to ``out`` (default reports/demo)."""
    from hybridloc.apps.replay import replay

    t0 = time.perf_counter()
    out = Path(out or "reports/demo")
    model = shipped_model()
    seq = demo_sequence(out / "data", seed=seed, progress=progress)
    res = replay(seq, out, method="hybrid", model=model, kidnaps=kidnaps, seed=seed, progress=progress)
    return DemoReport(res, time.perf_counter() - t0, kidnaps)
