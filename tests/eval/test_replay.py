"""run_stream / score_run and the re-initialization counts, on hand-made runs."""

import numpy as np
import pytest

from hybridloc.eval.methods import StepOut
from hybridloc.eval.replay import false_reinits, run_stream, score_run, silent_jumps, wrong_reinits
from hybridloc.eval.streams import splice
from hybridloc.formats import SequenceWriter, read_sequence
from hybridloc.sensors import LidarSpec


def test_false_reinits_outside_the_kidnap_windows():
    t = np.arange(100) / 8.0
    # re-inits at 0 (the cold-start init, never false) and 45, 95 (t - t[40] = 0.6 s, 6.9 s: inside the window)
    assert false_reinits([0, 45, 95], [40], t, budget_s=10) == 0
    assert false_reinits([0, 20, 45], [40], t, budget_s=10) == 1
    assert false_reinits([3, 30], [40], t, budget_s=5) == 1  # the first (cold-start) init at 3 never counts
    assert false_reinits([13], [40], t, budget_s=5) == 0
    good = np.ones(100, dtype=bool)
    good[55:70] = False  # the estimate was wrong before the re-init at 70: a late repair, not a false one
    assert false_reinits([0, 70, 90], [10], t, budget_s=2, good=good) == 1
    assert false_reinits([0, 70, 90], [10], t, budget_s=2) == 2


def test_silent_jumps_leave_a_correct_track_without_a_reinit():
    """Counted: a correct estimate (within 0.5 m, 10 deg) that is > 1 m off or > 45 deg turned one step later,
    outside the kidnap windows, at a step that is no re-initialization."""
    n = 20
    pos, yaw = np.full(n, 0.1), np.full(n, 2.0)
    steady = np.ones(n, bool)
    pos[5:8] = 30.0          # jump at 5 (counted once: 6 and 7 follow a wrong estimate)
    yaw[12] = 178.0          # a half turn in place at 12 (counted)
    pos[15] = 0.8            # 0.8 m: not a jump
    pos[17:19] = 5.0         # a jump at 17 that is a re-initialization (a false reinit, counted there)
    good = (pos < 0.5) & (yaw < 10.0)
    assert silent_jumps(pos, yaw, good, [0, 17], steady) == 2
    steady[12] = False       # inside a kidnap window: the teleport itself, not a jump
    assert silent_jumps(pos, yaw, good, [0, 17], steady) == 1
    assert silent_jumps(pos, yaw, good, [0], steady) == 2
    init = np.ones(n, bool)
    init[:6] = False          # before its first estimate a localizer has no track to leave
    assert silent_jumps(pos, yaw, good, [0, 17], steady, init) == 0
    init[:6] = True
    init[4] = False           # the step before the jump had no estimate
    assert silent_jumps(pos, yaw, good, [0, 17], steady, init) == 0


def test_wrong_reinits_are_switches_that_leave_the_estimate_wrong():
    t = np.arange(100) * 0.125  # 8 Hz
    good = np.ones(100, bool)
    good[30:60] = False  # wrong from step 30 to 59
    # step 0: cold start (never counted); 28: wrong 2 s (16 steps) later at 44 -> counted;
    # 50: correct at 66 -> not; 70: kidnap at 80 within 2 s -> skipped; 95: run ends first -> skipped
    assert wrong_reinits([0, 28, 50, 70, 95], [80], t, good, hold_s=2.0) == 1
    assert wrong_reinits([0, 28, 40], [], t, good, hold_s=2.0) == 2  # 40 -> 56, still wrong
    assert wrong_reinits([28], [], t, good) == 0  # the only entry is the cold start


class OffsetAfterKidnap:
    """Answers the ground truth, 2 m off for the 16 steps (2 s) after step 40, re-initializing at 0 and 56."""

    def __init__(self, gt):
        self.gt, self.k = gt, 0

    def step(self, ref, img, scan, odom, t):
        k, self.k = self.k, self.k + 1
        pose = self.gt[k] + ([2.0, 0.0, 0.0] if 40 <= k < 56 else 0.0)
        return StepOut(pose, "tracking", reinit=k in (0, 56), reason=f"step {k}", network_accepted=k % 2 == 0)


def test_score_run_of_a_known_answer(tmp_path):
    lidar = LidarSpec(num_beams=8)
    with SequenceWriter(tmp_path / "a", lidar) as w:
        for k in range(120):
            gt = np.array([0.05 * k, 1.0, 0.0])
            w.append(k / 8.0, np.full(8, 2.0, np.float32), gt, gt=gt)
    seq = read_sequence(tmp_path / "a")
    stream = splice([seq], [(0, 0, 40), (0, 60, 120)])  # a kidnap at step 40
    run = run_stream(OffsetAfterKidnap(stream.gt), "offset", stream)
    m = score_run(run, stream, budget_s=10.0, hold_s=2.0)
    assert m["steps"] == 100 and m["kidnaps"] == 1 and m["recovered"] == 1
    assert m["events"][0]["time_to_recover_s"] == pytest.approx(2.0)
    assert m["position_error_m"]["count"] == 100 and m["position_error_m"]["max"] == pytest.approx(2.0)
    assert m["position_error_m"]["mean"] == pytest.approx(16 * 2.0 / 100)
    assert m["reinits"] == 2 and m["reinit_reasons"] == ["step 0", "step 56"] and m["false_reinits"] == 0
    assert m["network_accept_rate"] == 0.5 and m["uninitialized_steps"] == 0
    assert set(m["step_ms"]) == {"count", "min", "median", "max", "mean", "rmse", "p95"}
