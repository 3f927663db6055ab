"""The odometry bookkeeping: only an absurd translation is a jump; every turn is motion."""

import math

import numpy as np

from hybridloc.mcl import MotionParams
from hybridloc.mcl.odometry import OdometryTracker


def _feed(steps):
    tr = OdometryTracker(MotionParams())
    flags: list[str] = []
    odom = np.zeros(3)
    tr.accept(odom, flags.append)
    for step in steps:
        odom = odom + np.asarray(step, float)
        tr.accept(odom, flags.append)
    return tr, flags


def test_a_half_turn_between_stored_scans_is_motion():
    """A log that stores a scan every 0.5 m: the robot turned 173 deg on the spot between two of them."""
    tr, flags = _feed([(0.5, 0.0, 0.0), (0.0, 0.0, math.radians(173.0))])
    np.testing.assert_allclose(tr.pending(), [0.5, 0.0, math.radians(173.0)], atol=1e-12)
    assert flags == []


def test_spikes_are_jumps_dropped_with_the_pending_motion():
    tr, flags = _feed([(0.3, 0.0, 0.0), (1500.0, -800.0, 0.0)])
    assert flags == ["odom_jump"] and np.array_equal(tr.reference, tr.latest)
    _, flags = _feed([(4.9, 0.0, 3.0)])  # bursts of logged odometry: applied
    assert flags == []
