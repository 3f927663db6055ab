"""Plot functions: each takes a matplotlib ``Axes`` and data and computes nothing of its own.

Only the CLI and notebooks import this module.
"""

from __future__ import annotations

import numpy as np


def map_extent(grid) -> list[float]:
    x0, y0, x1, y1 = grid.bounds
    return [x0, x1, y0, y1]


def plot_map(ax, grid, distance: bool = False, alpha: float = 1.0):
    """Draw an occupancy grid in world coordinates (free white, occupied black, unknown grey)."""
    img = np.full(grid.data.shape, 0.75)
    img[grid.free_mask] = 1.0
    img[grid.occupied_mask] = 0.0
    ax.imshow(img, origin="lower", cmap="gray", vmin=0, vmax=1, extent=map_extent(grid), alpha=alpha,
              interpolation="nearest")
    if distance:
        d = np.minimum(grid.distance_field(), 2.0)
        im = ax.imshow(np.ma.masked_where(~grid.free_mask, d), origin="lower", cmap="viridis",
                       extent=map_extent(grid), alpha=0.5, interpolation="nearest")
        ax.figure.colorbar(im, ax=ax, label="distance to obstacle (m, capped at 2)")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
    return ax


def plot_trajectory(ax, poses, label=None, **kw):
    """Draw a trajectory (N, 3) as a line."""
    p = np.asarray(poses)
    return ax.plot(p[:, 0], p[:, 1], label=label, **kw)
