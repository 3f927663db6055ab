"""Soak tests: ``hybridloc bench soak``'s loop (hybridloc.bench.soak), shorter. The full 100,000-step run is
the benchmark itself.

The bounds are what a working localizer meets with a margin and a stuck one cannot. At 8 Hz the short
run's longest non-tracking stretch is 20-60 steps (the cold start, or 'lost' after a kidnap until a network
hypothesis is checked). Its longest 'tracking more than 1 m off' stretch is heavy-tailed over seeds: the room is
mirror-symmetric and the session's 2-epoch network need not tell a pose from its mirror, so a kidnap may end on
the mirror pose until a fault or the next kidnap resets it. Over seeds 1-24 (this machine, 2026-12-22) that
stretch exceeded 200 steps in 5 of 24 runs with the motion model's counter-based draws and in 3 of 24 with the
NumPy draws before them (medians 130 and 101 steps), so one seed is a coin toss; the short test bounds the median
of three seeds. A localizer that never re-initializes after a kidnap fails the recovered count, and stays lost or
wrong for the hundreds of steps left in every run.

With scan odometry as the second motion source and no blind heavy tail (the default since 2026-12-22), seeds 1-12
(a scratch script calling ``run_soak`` as the test does): final status 'tracking' in 11 of 12 (seed 2 ends in a
'lost' stretch), longest wrong 'tracking' run median 120 steps (59-317; over 200 in 4 of 12: seeds 1, 3, 8, 12),
kidnaps recovered 11 of 13. (A first version of it, seeds 1-8: wrong-run median 101; with the heavy tail added
back 90; with neither 155, kidnaps 7 of 9.) Three seeds' median is still a coin toss against 200 steps (seeds 1-3:
302, 59, 226), so the short test takes five seeds and bounds their median by WRONG_MEDIAN_BOUND_STEPS: a working
localizer's medians lie near 120, a stuck one stays wrong for most of the 575 steps after its cold start.
"""

import numpy as np
import pytest

from hybridloc.bench.soak import run_soak, soak_failures

SHORT_BOUND_STEPS = 200  # 25 s at 8 Hz
WRONG_MEDIAN_BOUND_STEPS = 300  # median over seeds 1-5 of the longest wrong 'tracking' run


def _check(r, max_stuck, max_wrong):
    assert r["nans_seen"] == 0, r["violations"]
    assert soak_failures(r, max_rss_growth_mb=float("inf"), max_stuck_steps=max_stuck,
                         max_wrong_tracking_steps=max_wrong) == [], r["longest_status_run"]
    assert r["kidnaps"] >= 1 and r["kidnaps_recovered"] >= 1, r


def test_short_soak(tiny_runs):
    """600 steps with every fault (kidnap forced often) on the session's tiny network, seeds 1-5: no NaN, no
    violation, never stuck for long, the median longest wrong 'tracking' run within the bound, a kidnap
    recovered."""
    rates = {"kidnap": 1 / 500, "black": 1 / 100, "stuck": 1 / 150, "nan_burst": 1 / 150, "odom_nan": 1 / 100,
             "odom_spike": 1 / 300, "odom_reset": 1 / 700, "time_back": 1 / 200, "zero_scan": 1 / 300,
             "huge_scan": 1 / 300}
    runs = [run_soak(600, seed=s, run_dir=tiny_runs["fusion"], warmup=300, progress=False, rates=rates)
            for s in (1, 2, 3, 4, 5)]
    for r in runs:  # each: no NaN, no violation, never stuck; the wrong runs are bounded by their median
        assert r["nans_seen"] == 0, r["violations"]
        assert soak_failures(r, max_rss_growth_mb=float("inf"), max_stuck_steps=SHORT_BOUND_STEPS,
                             max_wrong_tracking_steps=float("inf")) == [], r["longest_status_run"]
    # a run may end inside a short 'lost' stretch after its last fault (seed 2; never stuck: bounded above), not
    # most of them
    assert sum(r["final_status"] == "tracking" for r in runs) >= 4, [r["longest_status_run"] for r in runs]
    wrong = [r["tracking_wrong_longest_run"] for r in runs]
    assert np.median(wrong) <= WRONG_MEDIAN_BOUND_STEPS, wrong
    r = runs[0]
    # a kidnap found again; not necessarily every one: a kidnap may end tracking the mirror pose (seed 1: one of
    # its two kidnaps recovered, with the NumPy draws and with the counter-based ones). The recovery rate is the
    # 20,000-step soak's (slow).
    assert r["kidnaps"] >= 2 and r["kidnaps_recovered"] >= 1, r
    assert all(r["faults"][k] > 0 for k in ("black", "stuck", "nan_burst", "odom_nan", "drop_image")), r["faults"]
    assert {"no_image", "no_valid_beams", "bad_odom"} <= set(r["flags_seen"]), r["flags_seen"]


@pytest.mark.slow
def test_soak_20000_steps_slow():
    """20,000 steps (about 40 s): RSS flat after warm-up, kidnaps recovered, never stuck (measured: longest
    'lost' run 32 steps, longest wrong 'tracking' run 75, 14 of 14 kidnaps recovered; the 100,000-step run of
    docs/reliability.md: 332 and 146)."""
    r = run_soak(20_000, seed=3, warmup=3000, progress=False, rates={"kidnap": 1 / 1500})
    _check(r, max_stuck=400, max_wrong=400)
    assert r["final_status"] in ("tracking", "recovering", "lost")
    assert r["rss_growth_after_warmup_mb"] < 30, r
    assert r["kidnaps"] >= 5
    assert r["kidnaps_recovered"] >= 0.6 * r["kidnaps"], r
