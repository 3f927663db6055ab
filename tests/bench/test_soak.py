"""The soak's pass/fail rule on hand-made figures (the soak loop itself: tests/reliability/test_soak.py)."""

from hybridloc.bench.soak import FaultSchedule, soak_failures


def _figures(**kw):
    r = {"violations": {}, "rss_growth_after_warmup_mb": 3.0, "tracking_wrong_longest_run": 40,
         "longest_status_run": {"tracking": 5000, "lost": 100, "uninitialized": 30}}
    r.update(kw)
    return r


def test_soak_failures_names_each_broken_bound():
    assert soak_failures(_figures(), 50, 120, 120) == []
    bad = soak_failures(_figures(violations={"nan_pose": 2}, rss_growth_after_warmup_mb=80.0,
                                 longest_status_run={"tracking": 10, "lost": 500}, tracking_wrong_longest_run=300),
                        50, 120, 120)
    assert bad == ["violations {'nan_pose': 2}", "RSS growth 80.0 MB", "longest non-tracking run 500 steps",
                   "longest wrong 'tracking' run 300 steps"]
    assert soak_failures(_figures(longest_status_run={"tracking": 99999}), 50, 120, 120) == []


def test_fault_schedule_is_seeded_and_keeps_bursts_going():
    import numpy as np

    a, b = (FaultSchedule(np.random.default_rng(4), {"black": 0.5}) for _ in range(2))
    sa, sb = [a.step() for _ in range(200)], [b.step() for _ in range(200)]
    assert sa == sb and a.counts == b.counts and a.counts["black"] > 0
    k = next(i for i, f in enumerate(sa) if "black" in f)
    assert "black" in sa[k + 1]  # a burst lasts at least 5 steps
