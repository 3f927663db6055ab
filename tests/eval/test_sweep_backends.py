"""The kidnap sweep gives the same results on the process pool and on a local Ray instance."""

import math

import numpy as np
import pytest

from hybridloc.eval.kidnap import KidnapConfig, run_experiment, summarize
from hybridloc.formats import SequenceWriter, read_sequence
from hybridloc.geometry import compose
from hybridloc.grid import load_map
from hybridloc.sensors import LidarSpec

LIDAR = LidarSpec(num_beams=90, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 90, range_max_m=10.0)


def _sequences(tmp_path, grid, n=2, frames=160):
    """Ray-cast scans along gentle arcs through the lab map; odometry = ground truth (no drift)."""
    rng = np.random.default_rng(3)
    seqs = []
    for s in range(n):
        pose = np.array([1.5 + 3 * s, 0.5, 0.4])
        gt = []
        for _ in range(frames):
            step = np.array([0.05, 0.0, 0.03 * np.sin(len(gt) / 15.0)])
            nxt = compose(pose, step)
            if not grid.is_free(nxt[None, :2])[0] or grid.distance_at(nxt[None, :2])[0] < 0.3:
                step = np.array([0.0, 0.0, 0.3])
                nxt = compose(pose, step)
            pose = nxt
            gt.append(pose.copy())
        gt = np.array(gt)
        ranges = grid.raycast_poses(gt, LIDAR.angles, LIDAR.range_max_m) + rng.normal(0, 0.01, (frames, 90))
        with SequenceWriter(tmp_path / f"s{s}", LIDAR, None, None) as w:
            for k in range(frames):
                w.append(k / 8.0, ranges[k].astype(np.float32), gt[k], gt=gt[k])
        seqs.append(read_sequence(tmp_path / f"s{s}"))
    return seqs


def _strip_timing(obj):
    if isinstance(obj, dict):
        timing = ("step_ms", "stage_ms_median", "step_ms_median")
        return {k: _strip_timing(v) for k, v in obj.items() if k not in timing}
    if isinstance(obj, list):
        return [_strip_timing(v) for v in obj]
    return obj


def _diff(x, y, path=""):
    """Paths where two nested results differ (NaN equals NaN)."""
    if isinstance(x, dict):
        return [d for k in x for d in _diff(x[k], y.get(k), f"{path}/{k}")]
    if isinstance(x, list):
        return [d for i, (u, v) in enumerate(zip(x, y)) for d in _diff(u, v, f"{path}[{i}]")]
    same = x == y or (isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y))
    return [] if same else [(path, x, y)]


def test_ray_and_process_pool_give_identical_results(tmp_path, lab_map_path):
    pytest.importorskip("ray")
    grid = load_map(lab_map_path)
    seqs = _sequences(tmp_path, grid)
    cfg = KidnapConfig(methods=("mcl", "amcl"), trials=2, kidnaps_per_trial=1, segment_s=12.0, seed=11,
                       cold_start=False, mcl_config={"n_particles": 300})
    local = run_experiment(cfg, lab_map_path, seqs, None, LIDAR, workers=2, backend="process", progress=False)
    ray = run_experiment(cfg, lab_map_path, seqs, None, LIDAR, backend="ray", progress=False)
    diffs = _diff(_strip_timing(local), _strip_timing(ray))
    assert not diffs, diffs[:10]
    s = summarize(local, cfg)
    assert s["mcl"]["kidnaps"] == 2 and s["mcl"]["tracking_error_mean_m"] < 0.2
