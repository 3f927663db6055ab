"""The kidnapping experiment: settings, summary, and the same results on every backend."""

import math
from pathlib import Path

import pytest
from lab_data import LAB_LIDAR, lab_sequences

from hybridloc.errors import ConfigError
from hybridloc.eval.kidnap import KidnapConfig, config_dict, run_experiment, summarize, tracking_vs_mcl
from hybridloc.grid import load_map
from hybridloc.mcl import MCLParams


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


LAB_MAP = Path(__file__).resolve().parents[2] / "maps" / "lab_small.yaml"


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    return LAB_MAP, lab_sequences(tmp_path_factory.mktemp("lab"), load_map(LAB_MAP))


CFG = dict(methods=("mcl", "amcl"), trials=2, kidnaps_per_trial=1, segment_s=12.0, seed=11, cold_start=False,
           mcl=MCLParams(n_particles=300))


def test_config_checks_its_settings_and_records_its_parameters():
    with pytest.raises(ConfigError, match="unknown method"):
        KidnapConfig(methods=("mcl", "nope"))
    with pytest.raises(ConfigError, match="segment_s"):
        KidnapConfig(segment_s=5.0, budget_s=10.0)
    d = config_dict(KidnapConfig(**CFG))
    assert d["methods"] == ["mcl", "amcl"] and d["mcl"]["n_particles"] == 300
    assert d["hybrid"]["gate"]["percentile"] == KidnapConfig().hybrid.gate.percentile and d["amcl"] is None


def test_serial_process_pool_and_ray_give_identical_results(lab):
    map_path, seqs = lab
    cfg = KidnapConfig(**CFG)
    serial = run_experiment(cfg, map_path, seqs, None, LAB_LIDAR, workers=1, progress=False)
    pool = run_experiment(cfg, map_path, seqs, None, LAB_LIDAR, workers=2, backend="process", progress=False)
    assert [r["trial"] for r in pool] == [0, 1] and [r["seed"] for r in pool] == [11, 12]
    assert not _diff(_strip_timing(serial), _strip_timing(pool))
    pytest.importorskip("ray")
    ray = run_experiment(cfg, map_path, seqs, None, LAB_LIDAR, backend="ray", progress=False)
    assert [r["trial"] for r in ray] == [0, 1]
    diffs = _diff(_strip_timing(pool), _strip_timing(ray))
    assert not diffs, diffs[:10]
    s = summarize(pool, cfg)
    assert s["mcl"]["kidnaps"] == 2 and s["mcl"]["tracking_error_mean_m"] < 0.2
    assert s["mcl"]["tracking_paired_trials"] == 2 and s["mcl"]["tracking_ratio_vs_mcl"] == 1.0


def _trial(hybrid_mean, hybrid_count, mcl_mean):
    return {"methods": {"hybrid": {"tracking_error_m": {"mean": hybrid_mean, "count": hybrid_count}},
                        "mcl": {"tracking_error_m": {"mean": mcl_mean, "count": 104}}}}


def test_tracking_is_compared_on_the_trials_where_both_converged():
    # trial 2: the hybrid never converged (no tracking steps); mcl's easy 0.007 m there must not count
    res = [_trial(0.026, 104, 0.025), _trial(0.030, 90, 0.029), _trial(math.nan, 0, 0.007)]
    got = tracking_vs_mcl(res, "hybrid")
    assert got["tracking_paired_trials"] == 2
    assert got["tracking_paired_m"] == pytest.approx(0.028)
    assert got["tracking_paired_mcl_m"] == pytest.approx(0.027)
    assert got["tracking_ratio_vs_mcl"] == pytest.approx(0.028 / 0.027)
    none = tracking_vs_mcl([_trial(math.nan, 0, 0.01)], "hybrid")
    assert none["tracking_paired_trials"] == 0 and math.isnan(none["tracking_ratio_vs_mcl"])
