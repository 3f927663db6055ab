"""The kidnap summary's paired tracking comparison, on hand-made trial results."""

import math

import pytest

from hybridloc.eval.kidnap import _tracking_vs_mcl


def _trial(hybrid_mean, hybrid_count, mcl_mean):
    return {"methods": {"hybrid": {"tracking_error_m": {"mean": hybrid_mean, "count": hybrid_count}},
                        "mcl": {"tracking_error_m": {"mean": mcl_mean, "count": 104}}}}


def test_tracking_is_compared_on_the_trials_where_both_converged():
    # trial 2: the hybrid never converged (no tracking steps); mcl's easy 0.007 m there must not count
    res = [_trial(0.026, 104, 0.025), _trial(0.030, 90, 0.029), _trial(math.nan, 0, 0.007)]
    got = _tracking_vs_mcl(res, "hybrid")
    assert got["tracking_paired_trials"] == 2
    assert got["tracking_paired_m"] == pytest.approx(0.028)
    assert got["tracking_paired_mcl_m"] == pytest.approx(0.027)
    assert got["tracking_ratio_vs_mcl"] == pytest.approx(0.028 / 0.027)
    none = _tracking_vs_mcl([_trial(math.nan, 0, 0.01)], "hybrid")
    assert none["tracking_paired_trials"] == 0 and math.isnan(none["tracking_ratio_vs_mcl"])


def test_wrong_reinits_are_switches_that_leave_the_estimate_wrong():
    import numpy as np

    from hybridloc.eval.replay import wrong_reinits

    t = np.arange(100) * 0.125  # 8 Hz
    good = np.ones(100, bool)
    good[30:60] = False  # wrong from step 30 to 59
    # step 0: cold start (never counted); 28: wrong 2 s (16 steps) later at 44 -> counted;
    # 50: correct at 66 -> not; 70: kidnap at 80 within 2 s -> skipped; 95: run ends first -> skipped
    assert wrong_reinits([0, 28, 50, 70, 95], [80], t, good, hold_s=2.0) == 1
    assert wrong_reinits([0, 28, 40], [], t, good, hold_s=2.0) == 2  # 40 -> 56, still wrong
    assert wrong_reinits([28], [], t, good) == 0  # the only entry is the cold start
