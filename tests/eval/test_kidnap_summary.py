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
