"""Recovery metrics (hybridloc.eval.trajectory) on hand-made error series at 8 Hz."""

import numpy as np
import pytest

from hybridloc.eval.trajectory import first_correct_time, good_mask, recovery_events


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


def test_first_correct_time_and_good_mask():
    t = np.arange(100) / 8.0
    pos, yaw = _errors(100, [(0, 16)])
    assert first_correct_time(t, pos, yaw) == pytest.approx(2.0)
    assert np.isnan(first_correct_time(t, np.full(100, 5.0), yaw))
    np.testing.assert_array_equal(good_mask([0.1, 0.6, 0.1], [1.0, 1.0, 12.0]), [True, False, False])
