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

With scan odometry as the second motion source and no blind heavy tail (the default since 2026-12-22), seeds 1-8
(a scratch script calling ``run_soak`` as the test does): final status 'tracking' in 7 of 8 (seed 2 ends 19 steps
into a 'lost' stretch), longest wrong 'tracking' run median 101 steps, longest 'lost' run median 20, kidnaps
recovered 9 of 9; with the heavy tail added back: 8 of 8, 90, 30, 9 of 9; with neither: 7 of 8, 155, 33, 7 of 9.
"""

import numpy as np
import pytest

from hybridloc.bench.soak import run_soak, soak_failures

SHORT_BOUND_STEPS = 200  # 25 s at 8 Hz


def _check(r, max_stuck, max_wrong):
    assert r["nans_seen"] == 0, r["violations"]
    assert soak_failures(r, max_rss_growth_mb=float("inf"), max_stuck_steps=max_stuck,
                         max_wrong_tracking_steps=max_wrong) == [], r["longest_status_run"]
    assert r["kidnaps"] >= 1 and r["kidnaps_recovered"] >= 1, r


def test_short_soak(tiny_runs):
    """600 steps with every fault (kidnap forced often) on the session's tiny network, seeds 1-3: no NaN, no
    violation, never stuck for long, the median longest wrong 'tracking' run within the bound, a kidnap
    recovered."""
    rates = {"kidnap": 1 / 500, "black": 1 / 100, "stuck": 1 / 150, "nan_burst": 1 / 150, "odom_nan": 1 / 100,
             "odom_spike": 1 / 300, "odom_reset": 1 / 700, "time_back": 1 / 200, "zero_scan": 1 / 300,
             "huge_scan": 1 / 300}
    runs = [run_soak(600, seed=s, run_dir=tiny_runs["fusion"], warmup=300, progress=False, rates=rates)
            for s in (1, 2, 3)]
    for r in runs:  # each: no NaN, no violation, never stuck; the wrong runs are bounded by their median
        assert r["nans_seen"] == 0, r["violations"]
        assert soak_failures(r, max_rss_growth_mb=float("inf"), max_stuck_steps=SHORT_BOUND_STEPS,
                             max_wrong_tracking_steps=float("inf")) == [], r["longest_status_run"]
    # a run may end inside a short 'lost' stretch after its last fault (seed 2: the last 19 steps; never stuck:
    # bounded above), not most of them
    assert sum(r["final_status"] == "tracking" for r in runs) >= 2, [r["longest_status_run"] for r in runs]
    wrong = [r["tracking_wrong_longest_run"] for r in runs]
    assert np.median(wrong) <= SHORT_BOUND_STEPS, wrong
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
