"""Robustness sweep of the shipped default MCL config (issue 15): on simulated sequences it tracks from a
known start with odometry noise from 0.25x to 4x of what the simulator draws by default, and with scans
0.05 m to 1.0 m of travel apart (a scan kept only after that much odometry), and with every odometry step off by the
same heading (a systematic error, as a miscalibrated wheel base gives), without per-case tuning.

Slow (about two minutes): ``pytest -m slow tests/eval/test_robustness_sweep.py``.
"""

import numpy as np
import pytest

from hybridloc.eval.tracking import keyframes, track, trajectory_metrics
from hybridloc.grid import load_map
from hybridloc.resources import resource_path
from hybridloc.schema import load_config
from hybridloc.sim.odometry import OdometryParams, simulate_odometry

SCALES = (0.25, 1.0, 4.0)
TRAVELS_M = (0.05, 0.25, 0.5, 1.0)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """One 90 s loop in the restaurant and one in the office (camera off: scans only)."""
    import dataclasses

    from hybridloc.formats import read_sequence
    from hybridloc.sim.recorder import SequencePlan, SimParams, simulate_sequence
    from hybridloc.sim.worlds import load_world

    out = []
    for k, name in enumerate(("restaurant", "office")):
        world = load_world(name)
        path = tmp_path_factory.mktemp("sweep") / name
        simulate_sequence(world, path, SequencePlan(name, "test", 700 + k, 720, "loop"),
                          dataclasses.replace(SimParams(), camera=None), seed=k,
                          map_yaml=resource_path("maps", f"{name}.yaml"))
        out.append(read_sequence(path))
    return out


@pytest.mark.slow
@pytest.mark.parametrize("scale", SCALES)
@pytest.mark.parametrize("travel_m", TRAVELS_M)
def test_default_config_tracks_across_noise_and_scan_spacing(runs, scale, travel_m):
    params = load_config(resource_path("configs", "mcl/default.yaml")).mcl
    sim = OdometryParams(*(a * scale for a in OdometryParams().alphas))
    for k, seq in enumerate(runs):
        gt = np.asarray(seq.gt)
        odom = simulate_odometry(gt, sim, np.random.default_rng([k, int(scale * 100)]))
        idx = keyframes(odom, travel_m, travel_m / 2)
        r = track("mcl", load_map(seq.map_path), seq.lidar, np.asarray(seq.times)[idx], odom[idx],
                  np.asarray(seq.ranges)[idx], gt[idx[0]], params, progress=False)
        m = trajectory_metrics(None, r["est"], gt[idx])
        assert m["pos_max_m"] < 0.5, (seq.name, scale, travel_m, m)  # measured: see the closing note


def _turned_increments(odom: np.ndarray, bias_rad: float) -> np.ndarray:
    """odom (K, 3) with every increment turned by ``bias_rad`` more at its end: a systematic heading error."""
    from hybridloc.geometry import compose, relative

    inc = relative(odom[:-1], odom[1:]) + np.array([0.0, 0.0, bias_rad])
    out = [odom[0]]
    for d in inc:
        out.append(compose(out[-1], d))
    return np.array(out)


@pytest.mark.slow
@pytest.mark.parametrize("travel_m", (0.5, 1.0))
@pytest.mark.parametrize("bias_deg", (-2.6, 2.6, 8.0))
def test_default_config_tracks_a_systematic_heading_error(runs, travel_m, bias_deg):
    """Scans kept every 0.5 / 1 m and every odometry step off by the same heading (2.6° a step: the real log of
    issue 15 that the old defaults lost; 8°: three times worse), on top of the simulator's default noise."""
    params = load_config(resource_path("configs", "mcl/default.yaml")).mcl
    for k, seq in enumerate(runs):
        gt = np.asarray(seq.gt)
        odom = simulate_odometry(gt, OdometryParams(), np.random.default_rng([k, 7]))
        idx = keyframes(odom, travel_m, travel_m / 2)
        biased = _turned_increments(odom[idx], np.radians(bias_deg))
        r = track("mcl", load_map(seq.map_path), seq.lidar, np.asarray(seq.times)[idx], biased,
                  np.asarray(seq.ranges)[idx], gt[idx[0]], params, progress=False)
        m = trajectory_metrics(None, r["est"], gt[idx])
        assert m["pos_max_m"] < 0.5, (seq.name, bias_deg, travel_m, m)  # measured: see the closing note
