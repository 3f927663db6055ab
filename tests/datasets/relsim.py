"""Simulated raw logs with relations, for the relation pose-graph tests (not a test module).

:func:`simulate` drives a robot twice around a 6 m x 4 m rectangle (scans at 5 Hz), records
odometry with a drift (a heading bias and noisy increments), and writes relations like the
Kümmerle files: one between consecutive key scans (every ``every`` scans) and loop closures
between the two laps, all from the true poses plus small noise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hybridloc.formats.relations import Relations
from hybridloc.formats.rosbag import BagData
from hybridloc.geometry import compose, relative
from hybridloc.sensors import LidarSpec


@dataclass
class SimLog:
    stamps: np.ndarray  # (S,) scan stamps
    truth: np.ndarray  # (S, 3)
    odom: np.ndarray  # (S, 3) odometry at the scan stamps
    relations: Relations
    key: np.ndarray  # (K,) scan indices of the key scans


def _rectangle(n_side: int, w: float, h: float) -> np.ndarray:
    """Poses (4 n_side, 3) around a w x h rectangle, turning 90 deg at the corners."""
    out = []
    for k, (length, th) in enumerate(((w, 0.0), (h, np.pi / 2), (w, np.pi), (h, -np.pi / 2))):
        start = [(0, 0), (w, 0), (w, h), (0, h)][k]
        for s in np.linspace(0, 1, n_side, endpoint=False):
            out.append((start[0] + s * length * np.cos(th), start[1] + s * length * np.sin(th), th))
    return np.array(out)


def simulate(seed: int = 0, every: int = 4, rel_sigma=(0.005, 0.005, 0.002), odom_sigma=0.02,
             heading_drift=0.01, loops: bool = True, t0: float = 100.0) -> SimLog:
    """A two-lap log (see the module docstring); ``odom_sigma`` (m per step, rad per step / 2)."""
    rng = np.random.default_rng(seed)
    lap = _rectangle(40, 6.0, 4.0)
    truth = np.vstack([lap, lap])
    n = truth.shape[0]
    stamps = t0 + 0.2 * np.arange(n)
    inc = relative(truth[:-1], truth[1:])
    noisy = inc + rng.normal(0, 1, inc.shape) * np.array([odom_sigma, odom_sigma, odom_sigma / 2])
    noisy[:, 2] += heading_drift
    odom = [truth[0]]
    for d in noisy:
        odom.append(compose(odom[-1], d))
    odom = np.array(odom)
    key = np.arange(0, n, every)
    pairs = [(key[k], key[k + 1]) for k in range(key.size - 1)]
    if loops:
        m = lap.shape[0]
        pairs += [(a, a + m) for a in key if a + m < n and a % (3 * every) == 0]
    a, b = np.array(pairs).T
    delta = relative(truth[a], truth[b]) + rng.normal(0, 1, (a.size, 3)) * np.asarray(rel_sigma)
    return SimLog(stamps, truth, odom, Relations(stamps[a], stamps[b], delta), key)


def simulate_smooth(seed: int = 0, n: int = 400, every: int = 3) -> SimLog:
    """A unicycle with varying speed (0.3 ± 0.2 m/s) and turn rate (±0.6 rad/s) at 5 Hz, exact
    odometry (one pose per 0.01 s of the continuous motion, so interpolation is exact to < 1 mm)
    and relations between consecutive key scans with 2 mm noise: the time offset is identifiable."""
    rng = np.random.default_rng(seed)
    t = np.arange(0, 0.2 * n, 0.01)
    v, w = 0.3 + 0.2 * np.sin(0.9 * t), 0.6 * np.sin(0.5 * t + 1.0)
    th = np.concatenate([[0.0], np.cumsum(w[:-1] * 0.01)])
    xy = np.concatenate([[[0.0, 0.0]], np.cumsum(np.column_stack([v * np.cos(th), v * np.sin(th)])[:-1] * 0.01, 0)])
    fine = np.column_stack([xy, th])
    stamps = 100.0 + 0.2 * np.arange(n)
    truth = fine[::20][:n]
    key = np.arange(0, n, every)
    a, b = key[:-1], key[1:]
    delta = relative(truth[a], truth[b]) + rng.normal(0, 0.002, (a.size, 3))
    sim = SimLog(stamps, truth, truth.copy(), Relations(stamps[a], stamps[b], delta), key)
    sim.fine_stamps, sim.fine_poses = 100.0 + t, fine
    return sim


def bag_of(sim: SimLog, beams: int = 8, odom: bool = True) -> BagData:
    """A BagData of the simulated log (random ranges; odometry at the scan stamps unless ``odom`` is False)."""
    rng = np.random.default_rng(1)
    lidar = LidarSpec(num_beams=beams, angle_min_rad=-1.0, angle_increment_rad=2.0 / (beams - 1),
                      range_min_m=0.1, range_max_m=10.0, rate_hz=5.0)
    b = BagData(lidar=lidar, scan_frame="laser", scan_stamps=sim.stamps,
                ranges=rng.uniform(0.5, 9.0, (sim.stamps.size, beams)).astype(np.float32))
    if odom:
        b.odom_frame, b.odom_child_frame = "odom", "base_link"
        b.odom_stamps, b.odom_poses = sim.stamps.copy(), sim.odom.copy()
    return b
