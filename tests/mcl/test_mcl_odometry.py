"""The odometry bookkeeping: a jump is judged by the speed a step implies, not by its size alone."""

import math

import numpy as np

from hybridloc.mcl import MotionParams
from hybridloc.mcl.odometry import OdometryTracker


def _feed(steps, dts):
    tr = OdometryTracker(MotionParams())
    flags: list[str] = []
    odom = np.zeros(3)
    tr.accept(odom, flags.append)
    for step, dt in zip(steps, dts):
        odom = odom + np.asarray(step, float)
        tr.accept(odom, flags.append, dt)
    return tr, flags


def test_a_half_turn_between_scans_seconds_apart_is_motion():
    """Scans stored every 0.5 m: the robot turned 173 deg on the spot between two of them (4 s apart)."""
    tr, flags = _feed([(0.5, 0.0, 0.0), (0.0, 0.0, math.radians(173.0))], [1.0, 4.0])
    np.testing.assert_allclose(tr.pending(), [0.5, 0.0, math.radians(173.0)], atol=1e-12)
    assert flags == []


def test_resets_and_spikes_are_jumps():
    tr, flags = _feed([(0.3, 0.0, 0.0), (8.0, 0.0, 0.0)], [0.1, 0.1])  # 8 m in 0.1 s
    assert flags == ["odom_jump"] and np.array_equal(tr.reference, tr.latest)  # dropped with pending motion
    _, flags = _feed([(8.0, 0.0, 0.0)], [10.0])  # 8 m in 10 s: a gap in the log, applied
    assert flags == []
    _, flags = _feed([(3.0, 0.0, 0.0), (0.0, 0.0, 3.0)], [0.01, 0.01])  # short steps and turns: applied
    assert flags == []  # (logged stamps are too coarse to judge a speed from a few millimetres)
    _, flags = _feed([(6.0, 0.0, 0.0), (0.5, 0.0, 3.0)], [None, None])  # no stamps: the distance rule
    assert flags == ["odom_jump"]
