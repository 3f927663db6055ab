"""Measurements on simulated worlds: how ambiguous single scans are (perceptual aliasing).

``scan_ambiguity`` compares scans of probe poses with scans of poses more than ``min_sep_m``
away and counts how often they are closer than the sensor noise:

* scan distance d(a, b) = mean |r_a - r_b| over the (subsampled) beams that return in both scans,
  a beam returning in one scan only counting as ``mismatch_m``;
* noise level = the ``noise_quantile`` of d between two independent noisy scans at one pose
  (over all probes): a smaller distance cannot be told from sensor noise;
* ``pair_share``: share of random probe pairs more than ``min_sep_m`` apart (same heading set)
  whose noise-free scans are closer than the noise level;
* ``lookalike_share``: share of probes that have a look-alike: some pose shifted by more than
  ``min_sep_m`` along x or y (0.05 m steps, same heading, reachable) whose noise-free scan is
  closer than the noise level to the probe's.
"""

from __future__ import annotations

import numpy as np

from hybridloc.sensors import LidarSpec
from hybridloc.sim.lidar import LidarNoiseParams, simulate_scan

__all__ = ["scan_distance", "scan_ambiguity"]


def scan_distance(a: np.ndarray, b: np.ndarray, range_max_m: float, mismatch_m: float = 1.0) -> np.ndarray:
    """Distances between scans a (..., B) and b (..., B) (broadcast) as defined in the module docstring."""
    va = np.isfinite(a) & (a < range_max_m)
    vb = np.isfinite(b) & (b < range_max_m)
    both = va & vb
    diff = np.where(both, np.abs(np.where(both, a, 0) - np.where(both, b, 0)), 0.0)
    diff = np.where(va ^ vb, mismatch_m, diff)
    n = np.maximum((va | vb).sum(axis=-1), 1)
    return diff.sum(axis=-1) / n


def scan_ambiguity(world, n_probes: int, rng: np.random.Generator, lidar: LidarSpec | None = None,
                   noise: LidarNoiseParams | None = None, min_sep_m: float = 5.0, beam_step: int = 4,
                   clearance_m: float = 0.4, shift_step_m: float = 0.05, noise_quantile: float = 0.95,
                   headings=(0.0, np.pi / 2, np.pi, -np.pi / 2)) -> dict:
    """Measure scan ambiguity in ``world`` (see module docstring). Returns a dict of figures."""
    from hybridloc.sim.planner import Planner

    lidar = lidar or LidarSpec()
    noise = noise or LidarNoiseParams(p_dropout=0.0, p_dropout_far=0.0, p_max=0.0, p_rand=0.0)
    g = world.grid
    pl = Planner(g, clearance_m, g.resolution)
    beams = lidar.angles[::beam_step]
    sub = LidarSpec(len(beams), float(beams[0]), lidar.angle_increment_rad * beam_step, lidar.range_min_m,
                    lidar.range_max_m, lidar.mount_pose, lidar.rate_hz)
    P = np.array([np.r_[pl.random_point(rng), rng.choice(headings)] for _ in range(n_probes)])

    def clean(poses):
        r = g.raycast_poses(poses, beams, lidar.range_max_m)
        r[r >= lidar.range_max_m] = np.inf
        return r

    Cp = clean(P)
    noisy_d = np.array([scan_distance(simulate_scan(g, p, sub, noise, rng), simulate_scan(g, p, sub, noise, rng),
                                      lidar.range_max_m) for p in P])
    level = float(np.quantile(noisy_d, noise_quantile))
    # random pairs with the same heading
    i, j = np.triu_indices(n_probes, 1)
    sep = np.hypot(*(P[i, :2] - P[j, :2]).T)
    same = np.isclose(P[i, 2], P[j, 2])
    m = (sep > min_sep_m) & same
    dpair = scan_distance(Cp[i[m]], Cp[j[m]], lidar.range_max_m)
    pair_share = float((dpair < level).mean()) if m.any() else float("nan")
    # look-alikes along the axes
    x0, y0, x1, y1 = g.bounds
    look = np.zeros(n_probes, bool)
    best = np.full(n_probes, np.inf)
    for k, p in enumerate(P):
        xs = np.arange(x0, x1, shift_step_m) + (p[0] - x0) % shift_step_m
        ys = np.arange(y0, y1, shift_step_m) + (p[1] - y0) % shift_step_m
        cand = np.concatenate([np.stack([xs, np.full_like(xs, p[1])], -1), np.stack([np.full_like(ys, p[0]), ys], -1)])
        cand = cand[np.hypot(*(cand - p[:2]).T) > min_sep_m]
        c = pl.to_cell(cand)
        cand = cand[pl.free[c[:, 1], c[:, 0]]]
        if len(cand) == 0:
            continue
        Q = np.column_stack([cand, np.full(len(cand), p[2])])
        d = scan_distance(Cp[k][None], clean(Q), lidar.range_max_m)
        best[k] = d.min()
        look[k] = best[k] < level
    return {
        "world": world.name,
        "probes": int(n_probes),
        "beams_used": int(len(beams)),
        "noise_level_m": level,
        "pairs_compared": int(m.sum()),
        "pair_share": pair_share,
        "lookalike_share": float(look.mean()),
        "median_best_other_m": float(np.median(best[np.isfinite(best)])) if np.isfinite(best).any() else float("nan"),
    }
