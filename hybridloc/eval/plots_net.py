"""Plots of the network evaluation (seed paper Fig. 5 and Fig. 6). Each function takes a matplotlib
``Axes`` and data and computes nothing; only the jobs (hybridloc.apps) and notebooks
import this module."""

from __future__ import annotations

import numpy as np

from hybridloc.eval.plots import plot_map

# paper's Fig. 6 colours: kept at 70 % (red), 70–80 % (orange), 80–90 % (green), rejected at 90 % (blue)
BAND_COLOURS = ("tab:red", "tab:orange", "tab:green", "tab:blue")
BAND_LABELS = ("<= 70 % th.", "70-80 % th.", "80-90 % th.", "> 90 % th.")


def plot_uncertainty_vs_error(ax, err, u, bands, thresholds: dict, kept: dict | None = None,
                              xlabel: str = "error", ylabel: str = "uncertainty", log_y: bool = True):
    """Fig. 6: error (x) against uncertainty (y), coloured by threshold band, dashed threshold lines.

    Args: err, u (N,); bands (N,) from metrics.threshold_bands; thresholds {P: th} (inf skipped);
    kept {P: (count, share)} to annotate the lines.
    """
    for b in range(len(BAND_COLOURS)):
        m = np.asarray(bands) == b
        if np.any(m):
            ax.scatter(np.asarray(err)[m], np.asarray(u)[m], s=4, c=BAND_COLOURS[b], label=BAND_LABELS[b],
                       alpha=0.7, linewidths=0)
    for p, th in sorted(thresholds.items()):
        if th is None or not np.isfinite(th):
            continue
        ax.axhline(th, color="k", ls="--", lw=0.8)
        txt = f"{p}%: {th:.3g}"
        if kept and p in kept:
            c, s = kept[p]
            txt += f" ({c}, {100 * s:.0f}%)"
        ax.annotate(txt, xy=(1.0, th), xycoords=("axes fraction", "data"), xytext=(3, 0),
                    textcoords="offset points", va="center", fontsize=7)
    if log_y:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7, markerscale=3, loc="lower right")
    return ax


def plot_threshold_trajectory(ax, gt_xy, pred_xy, keep, title: str = ""):
    """Fig. 5: ground-truth trajectory (line) and the kept network positions (dots)."""
    gt_xy, pred_xy, keep = np.asarray(gt_xy), np.asarray(pred_xy), np.asarray(keep, dtype=bool)
    ax.plot(gt_xy[:, 0], gt_xy[:, 1], "-", color="k", lw=1.0, label="ground truth")
    ax.scatter(pred_xy[keep, 0], pred_xy[keep, 1], s=3, c="tab:red", label=f"network ({keep.sum()})", zorder=3)
    ax.set_title(title, fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(fontsize=6, loc="best")
    return ax


def plot_risk_coverage(ax, coverage, risk, label: str | None = None, ylabel: str = "mean error of kept"):
    """Risk–coverage curve (coverage on x, risk on y)."""
    ax.plot(np.asarray(coverage) * 100, risk, label=label)
    ax.set_xlabel("coverage (%)")
    ax.set_ylabel(ylabel)
    if label:
        ax.legend(fontsize=7)
    return ax


def plot_train_curves(ax, epochs, train_loss, val_loss):
    """Training and validation loss per epoch."""
    ax.plot(epochs, train_loss, label="train")
    ax.plot(epochs, val_loss, label="val")
    ax.set_xlabel("epoch")
    ax.set_ylabel("loss")
    ax.legend(fontsize=7)
    return ax


def plot_modes_on_map(ax, grid, gt_pose, mode_pose, radius_m, weight, accepted, title: str = "",
                      arrow_m: float = 0.6):
    """The K modes of one frame over the map: the truth (black star and heading), each mode's mean (dot,
    size by weight, green if accepted by the gate, red if not), its 2σ circle (radius_m, m) and heading.

    Args: grid an OccupancyGrid or None (no map drawn); gt_pose (3,); mode_pose (K, 3); radius_m, weight (K,);
    accepted (K,) bool.
    """
    from matplotlib.patches import Circle

    if grid is not None:
        plot_map(ax, grid)
    mp, r, w, acc = np.asarray(mode_pose), np.asarray(radius_m), np.asarray(weight), np.asarray(accepted, bool)
    for k in range(mp.shape[0]):
        if not np.all(np.isfinite(mp[k])):
            continue
        c = "tab:green" if acc[k] else "tab:red"
        wk = float(w[k]) if np.isfinite(w[k]) else 0.0
        if np.isfinite(r[k]):
            ax.add_patch(Circle((mp[k, 0], mp[k, 1]), float(r[k]), fill=False, color=c, lw=1.0, alpha=0.8))
        ax.scatter([mp[k, 0]], [mp[k, 1]], s=20 + 180 * wk, c=c, alpha=0.8, zorder=3, linewidths=0)
        ax.plot([mp[k, 0], mp[k, 0] + arrow_m * np.cos(mp[k, 2])], [mp[k, 1], mp[k, 1] + arrow_m * np.sin(mp[k, 2])],
                color=c, lw=1.0)
        ax.annotate(f"{k}: {wk:.2f}", (mp[k, 0], mp[k, 1]), xytext=(4, 4), textcoords="offset points", fontsize=7,
                    color=c)
    g = np.asarray(gt_pose)
    ax.scatter([g[0]], [g[1]], marker="*", s=120, c="k", zorder=4, label="truth")
    ax.plot([g[0], g[0] + arrow_m * np.cos(g[2])], [g[1], g[1] + arrow_m * np.sin(g[2])], color="k", lw=1.2)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=8)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    return ax
