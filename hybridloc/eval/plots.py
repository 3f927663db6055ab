"""Plot functions: each takes a matplotlib ``Axes`` and data and computes nothing of its own.

Only the jobs (hybridloc.apps) and notebooks import this module.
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


STATUS_COLORS = {"uninitialized": "#999999", "tracking": "#2ca02c", "lost": "#d62728", "recovering": "#ff7f0e"}


def plot_replay_trajectory(ax, grid, gt, est, net_poses=None, net_accepted=None, kidnap_steps=(), title=None):
    """Map, ground truth, estimate, and network poses (accepted: green dots, rejected: red crosses)."""
    plot_map(ax, grid)
    gt = np.asarray(gt)
    est = np.asarray(est)
    ax.plot(gt[:, 0], gt[:, 1], "-", color="k", lw=1.2, label="ground truth")
    ax.plot(est[:, 0], est[:, 1], "-", color="#1f77b4", lw=1.0, alpha=0.9, label="estimate")
    if net_poses is not None:
        npz = np.asarray(net_poses)
        acc = np.asarray(net_accepted, dtype=bool)
        ok = np.all(np.isfinite(npz), axis=1)
        ax.plot(npz[ok & acc, 0], npz[ok & acc, 1], ".", ms=3, color="#2ca02c", label="network (accepted)")
        ax.plot(npz[ok & ~acc, 0], npz[ok & ~acc, 1], "x", ms=3, color="#d62728", label="network (rejected)")
    for k in kidnap_steps:
        ax.plot(gt[k, 0], gt[k, 1], "*", ms=12, color="#9467bd")
    if len(kidnap_steps):
        ax.plot([], [], "*", ms=12, color="#9467bd", label="kidnap")
    ax.legend(loc="upper right", fontsize=7)
    if title:
        ax.set_title(title)
    return ax


def plot_error_status(ax_err, ax_status, t, pos_err, yaw_err_deg, status, kidnap_steps=(), budget_s=None):
    """Position / heading error over time and the status band below."""
    t = np.asarray(t)
    ax_err.plot(t, pos_err, color="#1f77b4", lw=1, label="position error (m)")
    ax_err.set_ylabel("position error (m)")
    ax_err.set_yscale("symlog", linthresh=0.1)
    ax2 = ax_err.twinx()
    ax2.plot(t, yaw_err_deg, color="#ff7f0e", lw=0.8, alpha=0.7, label="heading error (deg)")
    ax2.set_ylabel("heading error (deg)")
    for k in kidnap_steps:
        ax_err.axvline(t[k], color="#9467bd", ls="--", lw=1)
        if budget_s:
            ax_err.axvspan(t[k], t[k] + budget_s, color="#9467bd", alpha=0.07)
    codes = {s: i for i, s in enumerate(STATUS_COLORS)}
    c = [STATUS_COLORS.get(s, "#000000") for s in status]
    ax_status.scatter(t, [codes.get(s, -1) for s in status], c=c, s=4, marker="s")
    ax_status.set_yticks(range(len(codes)), list(codes))
    ax_status.set_xlabel("time (s)")
    return ax_err, ax_status


def plot_particles(ax, grid, poses, gt_pose=None, est_pose=None, weights=None):
    """One animation frame: particles (N, 3) over the map, the true and the estimated pose."""
    plot_map(ax, grid)
    p = np.asarray(poses)
    ax.scatter(p[:, 0], p[:, 1], s=1, c="#1f77b4" if weights is None else weights, alpha=0.5)
    if gt_pose is not None:
        ax.plot(gt_pose[0], gt_pose[1], "o", color="k", ms=6)
    if est_pose is not None:
        ax.plot(est_pose[0], est_pose[1], "o", color="#d62728", ms=4)
    return ax


def plot_kidnap_summary(ax_rate, ax_ttr, summary: dict):
    """Bar chart of recovery rate and median time to recover per method."""
    names = list(summary)
    rate = [100 * summary[n]["recovery_rate"] for n in names]
    ttr = [summary[n]["time_to_recover_median_s"] for n in names]
    ax_rate.bar(names, rate, color="#2ca02c")
    ax_rate.set_ylabel("recovered (%)")
    ax_rate.set_ylim(0, 105)
    ax_ttr.bar(names, ttr, color="#1f77b4")
    ax_ttr.set_ylabel("median time to recover (s)")
    for ax in (ax_rate, ax_ttr):
        ax.tick_params(axis="x", rotation=30)
    return ax_rate, ax_ttr
