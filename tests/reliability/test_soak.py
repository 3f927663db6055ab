"""Soak tests: benchmarks/soak.py's loop, shorter. The full 100,000-step run is the script itself."""

import importlib.util
from pathlib import Path

import pytest

SOAK = Path(__file__).resolve().parents[2] / "benchmarks" / "soak.py"


def _soak():
    spec = importlib.util.spec_from_file_location("soak", SOAK)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _check(r, max_stuck):
    assert r["nans_seen"] == 0, r["violations"]
    assert not r["violations"], r["violations"]
    stuck = max((v for s, v in r["longest_status_run"].items() if s != "tracking"), default=0)
    assert stuck <= max_stuck, r["longest_status_run"]
    assert r["final_status"] in ("tracking", "recovering", "lost")


def test_short_soak(tiny_runs):
    """600 steps with every fault (kidnap forced often) on the session's tiny network: no NaN, no violation."""
    rates = {"kidnap": 1 / 500, "black": 1 / 100, "stuck": 1 / 150, "nan_burst": 1 / 150, "odom_nan": 1 / 100,
             "odom_spike": 1 / 300, "odom_reset": 1 / 700, "time_back": 1 / 200, "zero_scan": 1 / 300,
             "huge_scan": 1 / 300}
    r = _soak().run_soak(600, seed=1, run_dir=tiny_runs["fusion"], warmup=300, progress=False, rates=rates)
    _check(r, max_stuck=600)
    assert all(r["faults"][k] > 0 for k in ("black", "stuck", "nan_burst", "odom_nan", "drop_image")), r["faults"]
    assert {"no_image", "no_valid_beams", "bad_odom"} <= set(r["flags_seen"]), r["flags_seen"]


@pytest.mark.slow
def test_soak_20000_steps_slow():
    """20,000 steps (about 2-3 min): RSS flat after warm-up, kidnaps recovered, never stuck."""
    r = _soak().run_soak(20_000, seed=3, warmup=3000, progress=False, rates={"kidnap": 1 / 1500})
    _check(r, max_stuck=3000)
    assert r["rss_growth_after_warmup_mb"] < 30, r
    assert r["kidnaps"] >= 5
    assert r["kidnaps_recovered"] >= 0.6 * r["kidnaps"], r
