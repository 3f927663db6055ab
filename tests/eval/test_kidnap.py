"""The kidnapping experiment: settings, summary (with what the network offered), and the same results on every
backend."""

import math
from pathlib import Path

import numpy as np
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


def _mode(x, y, th, w):
    from hybridloc.net import ModePrediction

    return ModePrediction(np.array([x, y, th]), 0.1, 0.01, 0.05, 0.05, 0.005, 0.005, 0.01, w)


def test_network_offers_times_the_first_output_near_the_truth_after_each_kidnap():
    from hybridloc.eval.kidnap import network_offers
    from hybridloc.eval.methods import PredictionCache
    from hybridloc.eval.streams import ReplayStream
    from hybridloc.net import Prediction

    # 8 steps at 1 s; truth at (k, 0, 0); kidnaps at steps 2 and 5; budget 2 s
    n = 8
    gt = np.stack([np.arange(n, dtype=float), np.zeros(n), np.zeros(n)], 1)
    stream = ReplayStream([], np.stack([np.zeros(n, int), np.arange(n)], 1), np.arange(n, dtype=float),
                          np.zeros((n, 3)), gt, [2, 5])
    preds, acc, modes = {}, {}, {}
    for k in range(n):
        far = _mode(k + 5.0, 0.0, 0.0, 0.6)
        near = _mode(k + 0.8, 0.3, 0.1, 0.4)  # 0.85 m and 5.7 deg off: near
        preds[(0, k)] = Prediction.from_modes((far, near), 0)
        acc[(0, k)] = k != 2           # step 2 rejected by the gate
        modes[(0, k)] = (0,) if k in (3, 5, 6, 7) else (0, 1)  # the near mode not accepted on steps 3, 5, 6, 7
    cache = PredictionCache(preds, acc, "fusion", LAB_LIDAR, modes)
    # kidnap at 2: step 2 rejected, step 3 only the far mode accepted, step 4 (2 s later) offers
    # kidnap at 5: steps 5..7 accept only the far mode: no offer
    got = network_offers(stream, cache, 2.0)
    assert got[0] == 2.0 and math.isnan(got[1])
    assert math.isnan(network_offers(stream, cache, 1.0)[0])  # step 4 is 2 s after the teleport
    assert network_offers(stream, cache, 2.0, gated=False) == [0.0, 0.0]  # every mode, every output
    assert math.isnan(network_offers(stream, cache, 2.0, gated=False, heading_rad=math.radians(5))[0])
    assert math.isnan(network_offers(stream, cache, 2.0, gated=False, radius_m=0.8)[0])


def _method_result():
    return {"events": [{"recovered": True, "time_to_recover_s": 0.5, "error_after_m": 0.1},
                       {"recovered": False, "time_to_recover_s": math.nan, "error_after_m": math.nan}],
            "steady_steps": 10, "false_reinits": 0, "tracking_error_m": {"mean": 0.02, "count": 5},
            "step_ms": {"median": 1.0}}


def test_the_summary_counts_what_the_network_offered_gated_and_ungated():
    from hybridloc.eval.kidnap import summary_markdown

    cfg = KidnapConfig(methods=("amcl", "hybrid", "hybrid-nogate"), trials=2, kidnaps_per_trial=2)
    res = [{"methods": {m: _method_result() for m in cfg.methods}, "network_offers_s": [0.25, math.nan],
            "network_offers_ungated_s": [0.0, 1.5]} for _ in range(2)]
    s = summarize(res, cfg)
    assert "network_offered" not in s["amcl"]
    assert s["hybrid"]["network_offered"] == 2 and s["hybrid"]["network_offer_median_s"] == 0.25
    assert s["hybrid-nogate"]["network_offered"] == 4 and s["hybrid-nogate"]["network_offer_median_s"] == 0.75
    md = summary_markdown(s, cfg)
    assert "- hybrid: 2/4, first offer median 0.25 s" in md and "- hybrid-nogate: 4/4" in md
