"""Plots of simulated datasets: trajectories over the map (like the paper's Fig. 4) and sample frames.

Each function takes matplotlib Axes and data and computes nothing of its own (the CLI prepares
the data). Only the jobs (hybridloc.apps) and notebooks import this module.
"""

from __future__ import annotations

import numpy as np

from hybridloc.eval.plots import plot_map

__all__ = ["plot_trajectories", "plot_sample_frame"]


def plot_trajectories(ax, grid, trajectories, labels=None, colors=None, linewidth: float = 1.0):
    """Draw the map and trajectories (list of (F, 3) poses); start = gold circle, end = downward star."""
    plot_map(ax, grid)
    for i, tr in enumerate(trajectories):
        tr = np.asarray(tr)
        c = None if colors is None else colors[i]
        lab = None if labels is None else labels[i]
        (line,) = ax.plot(tr[:, 0], tr[:, 1], lw=linewidth, color=c, label=lab)
        ax.plot(tr[0, 0], tr[0, 1], "o", color="gold", ms=4, mec="k", mew=0.4)
        ax.plot(tr[-1, 0], tr[-1, 1], "v", color=line.get_color(), ms=5, mec="k", mew=0.4)


def plot_sample_frame(ax_image, ax_scan, image, scan_xy, title: str = "", range_max_m: float | None = None):
    """Show a camera image (H, W, 3) and scan points (M, 2) in the robot frame (x forward, drawn up)."""
    if image is not None:
        ax_image.imshow(image)
    else:
        ax_image.text(0.5, 0.5, "no camera", ha="center", va="center", transform=ax_image.transAxes)
    ax_image.set_title(title, fontsize=8)
    ax_image.axis("off")
    pts = np.asarray(scan_xy)
    ax_scan.scatter(-pts[:, 1], pts[:, 0], s=0.5, c="tab:red")
    ax_scan.plot([0], [0], marker=(3, 0, 0), color="k", ms=8)
    if range_max_m is not None:
        lim = min(range_max_m, 8.0)
        ax_scan.set_xlim(-lim, lim)
        ax_scan.set_ylim(-lim, lim)
    ax_scan.set_aspect("equal")
    ax_scan.tick_params(labelsize=6)
