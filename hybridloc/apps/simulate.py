"""What ``hybridloc simulate`` runs: a simulated dataset (sequences, split.yaml, map) and its preview figures.

Writes ``out`` (see :func:`hybridloc.sim.recorder.simulate_dataset`) and, with ``previews=True``,
``out/trajectories.png`` (map and every ground-truth trajectory, coloured by split) and
``out/samples.png`` (camera frames with their scans).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["SimulationReport", "simulate", "write_previews"]

SPLIT_COLOURS = {"train": "tab:blue", "val": "tab:orange", "test": "tab:green"}


@dataclass
class SimulationReport:
    """What :func:`simulate` returns: the dataset folder, its sequence plans, the world, the wall time (s)
    and the preview files written."""

    out: Path
    plans: list
    world: object
    seconds: float
    previews: list = field(default_factory=list)

    def summary_line(self) -> str:
        """Sequences and frames per split, and the frame rate of the run."""
        n = sum(p.n_frames for p in self.plans)
        counts = {s: sum(p.n_frames for p in self.plans if p.split == s) for s in ("train", "val", "test")}
        return (f"{self.out}: {len(self.plans)} sequences, {n} frames (train {counts['train']}, val {counts['val']}, "
                f"test {counts['test']}) in {self.seconds:.1f} s ({n / max(self.seconds, 1e-9):.1f} frames/s)")


def simulate(world, preset: str, seed: int, out, params=None, progress: bool = True, only: int | None = None,
             previews: bool = True) -> SimulationReport:
    """Simulate dataset ``preset`` of ``world`` (a name or a map YAML) with ``seed`` into ``out``.

    ``params``: a :class:`hybridloc.sim.recorder.SimParams` (None: defaults); ``only``: the first N sequences.
    """
    from hybridloc.errors import ConfigError
    from hybridloc.sim.recorder import PRESETS, simulate_dataset

    if preset not in PRESETS:
        raise ConfigError(f"--preset: unknown preset {preset!r}; choose one of {sorted(PRESETS)}")
    if only is not None and only < 1:
        raise ConfigError(f"--sequences: must be >= 1, got {only}")
    t0 = time.perf_counter()
    path, plans, w = simulate_dataset(world, preset, seed, out, params, progress=progress, only=only)
    rep = SimulationReport(path, plans, w, time.perf_counter() - t0)
    if previews:
        rep.previews = write_previews(path)
    return rep


def _trajectories_figure(ds, seqs, grid, name: str):
    import matplotlib.pyplot as plt

    from hybridloc.eval.plots_sim import plot_trajectories

    split_of = {n: s for s in ("train", "val", "test") for n in ds.split_names(s)}
    w, h = grid.size_m
    fig, ax = plt.subplots(figsize=(min(16, max(6, w / 3)), min(12, max(4, h / 3)) + 0.6))
    plot_trajectories(ax, grid, [np.asarray(s.gt) for s in seqs], [split_of[s.name] for s in seqs],
                      [SPLIT_COLOURS[split_of[s.name]] for s in seqs], linewidth=0.8)
    handles = [plt.Line2D([], [], color=c, label=k) for k, c in SPLIT_COLOURS.items()]
    ax.legend(handles=handles, loc="upper right", fontsize=8)
    ax.set_title(f"{name}: {len(seqs)} sequences (start: gold circle, end: triangle)")
    return fig


def _samples_figure(seqs):
    import matplotlib.pyplot as plt

    from hybridloc.eval.plots_sim import plot_sample_frame
    from hybridloc.geometry import transform_points

    k = min(6, len(seqs))
    picks = [seqs[int(i)] for i in np.linspace(0, len(seqs) - 1, k).round()]
    fig, axs = plt.subplots(2, k, figsize=(2.6 * k, 4.6), squeeze=False)
    for j, s in enumerate(picks):
        fr = s[len(s) // 2]
        ok = fr.scan.valid
        ang = fr.scan.angles[ok]
        r = fr.scan.ranges[ok].astype(float)
        pts = transform_points(np.asarray(s.lidar.mount_pose), np.stack([r * np.cos(ang), r * np.sin(ang)], -1))
        plot_sample_frame(axs[0, j], axs[1, j], fr.image, pts, f"{s.name} #{fr.index}", s.lidar.range_max_m)
    return fig


def write_previews(out) -> list[Path]:
    """trajectories.png (map + all ground-truth trajectories) and samples.png (frames with scans) of the
    dataset in ``out``; returns their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hybridloc.apps.files import save_png
    from hybridloc.formats.sequence import Dataset
    from hybridloc.grid import load_map

    out = Path(out)
    ds = Dataset(out)
    seqs = ds.sequences("all")
    grid = load_map(seqs[0].map_path)
    files = []
    for fn, fig in (("trajectories.png", _trajectories_figure(ds, seqs, grid, out.name)),
                    ("samples.png", _samples_figure(seqs))):
        files.append(save_png(fig, out / fn))
        plt.close(fig)
    return files
