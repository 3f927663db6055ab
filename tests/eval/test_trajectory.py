import numpy as np
import pytest

from hybridloc.eval.replay import false_reinits
from hybridloc.eval.trajectory import error_stats, first_correct_time, pose_errors, recovery_events


def test_pose_errors_hand_values():
    est = np.array([[0.0, 0.0, np.deg2rad(179.0)], [3.0, 4.0, 0.0]])
    gt = np.array([[0.0, 0.0, np.deg2rad(-179.0)], [0.0, 0.0, 0.5]])
    pos, yaw = pose_errors(est, gt)
    np.testing.assert_allclose(pos, [0.0, 5.0])
    np.testing.assert_allclose(yaw, [2.0, np.rad2deg(0.5)])


def test_error_stats():
    s = error_stats(np.array([1.0, 2.0, 3.0, 4.0]))
    assert (s["min"], s["median"], s["max"], s["mean"]) == (1.0, 2.5, 4.0, 2.5)
    assert s["rmse"] == pytest.approx(np.sqrt(7.5))
    assert error_stats(np.array([]))["count"] == 0


def _errors(n, bad):
    pos = np.full(n, 0.1)
    yaw = np.full(n, 1.0)
    for a, b in bad:
        pos[a:b] = 3.0
    return pos, yaw


def test_recovery_time_hand_computed():
    t = np.arange(200) / 8.0  # 8 Hz
    # kidnap at step 40, wrong until step 60, then correct: recovered 20 steps = 2.5 s later
    pos, yaw = _errors(200, [(40, 60)])
    ev = recovery_events(t, pos, yaw, [40], budget_s=10, hold_s=2)
    assert ev[0].recovered and ev[0].time_to_recover_s == pytest.approx(2.5)
    assert ev[0].error_after_m == pytest.approx(0.1)


def test_short_correct_stretch_does_not_count():
    t = np.arange(300) / 8.0
    # correct for 1 s (8 steps) at 60..68, wrong again, correct for good from step 100
    pos, yaw = _errors(300, [(40, 60), (68, 100)])
    ev = recovery_events(t, pos, yaw, [40], budget_s=10, hold_s=2)
    assert ev[0].recovered and ev[0].time_to_recover_s == pytest.approx(60 / 8)


def test_budget_exceeded_and_heading_tolerance():
    t = np.arange(300) / 8.0
    pos, yaw = _errors(300, [(40, 130)])  # 90 steps = 11.25 s > 10 s budget
    assert not recovery_events(t, pos, yaw, [40])[0].recovered
    pos, yaw = _errors(300, [])
    yaw[40:] = 15.0  # position fine but heading 15 deg > 10 deg tolerance
    assert not recovery_events(t, pos, yaw, [40])[0].recovered


def test_recovery_window_stops_at_next_kidnap():
    t = np.arange(200) / 8.0
    pos, yaw = _errors(200, [(40, 60), (70, 200)])  # correct only 10 steps before the next kidnap at 70
    ev = recovery_events(t, pos, yaw, [40, 70])
    assert not ev[0].recovered and not ev[1].recovered


def test_first_correct_time_and_false_reinits():
    t = np.arange(100) / 8.0
    pos, yaw = _errors(100, [(0, 16)])
    assert first_correct_time(t, pos, yaw) == pytest.approx(2.0)
    assert np.isnan(first_correct_time(t, np.full(100, 5.0), yaw))
    # re-inits at 0 (the cold-start init, never false) and 45, 95 (t - t[40] = 0.6 s, 6.9 s: inside the window)
    assert false_reinits([0, 45, 95], [40], t, budget_s=10) == 0
    assert false_reinits([0, 20, 45], [40], t, budget_s=10) == 1
    assert false_reinits([3, 30], [40], t, budget_s=5) == 1  # the first (cold-start) init at 3 never counts
    assert false_reinits([13], [40], t, budget_s=5) == 0
    good = np.ones(100, dtype=bool)
    good[55:70] = False  # the estimate was wrong before the re-init at 70: a late repair, not a false one
    assert false_reinits([0, 70, 90], [10], t, budget_s=2, good=good) == 1
    assert false_reinits([0, 70, 90], [10], t, budget_s=2) == 2
