"""The filter's odometry bookkeeping: validated odometry, jumps, and the update thresholds.

The MCL moves its particles by the odometry travelled since its last filter step (``reference`` ->
``latest``) and runs a filter step only when that exceeds ``update_min_d_m`` or ``update_min_a_rad``
(amcl's ``update_min_d`` / ``update_min_a``). An odometry step longer than ``max_step_d_m`` (a spike, or
a reset far from the origin: :meth:`OdometryTracker.is_jump`) is dropped with the motion not yet
applied; every turn is applied.
"""

from __future__ import annotations

import math

import numpy as np

from hybridloc.geometry import relative, wrap_angle
from hybridloc.mcl.params import MotionParams
from hybridloc.sensors import as_odometry

__all__ = ["OdometryTracker"]


class OdometryTracker:
    """Odometry at the last filter step (``reference``) and the latest accepted odometry (``latest``)."""

    def __init__(self, params: MotionParams):
        self.params = params
        self.reference: np.ndarray | None = None
        self.latest: np.ndarray | None = None

    def accept(self, odom, flag) -> bool:
        """Take a cumulative odometry pose (3,); True if it is usable.

        ``flag(name)`` reports ``odom_invalid`` (NaN / inf / beyond 1e9 m: ignored) and ``odom_jump`` (the
        step is not applied; later steps are relative to the new odometry). InputError if ``odom`` is not 3
        numbers.
        """
        o = as_odometry(odom)
        if o is None:
            flag("odom_invalid")
            return False
        o = o.copy()
        o[2] = wrap_angle(o[2])
        if self.latest is None:
            self.reference = self.latest = o
            return True
        if self.is_jump(relative(self.latest, o)):
            flag("odom_jump")
            # drop the jump and the motion not yet applied (below update_min_d / update_min_a);
            # re-anchoring through compose(o, inverse(pending)) loses metres to cancellation at large |o|
            self.reference = o
        self.latest = o
        return True

    def is_jump(self, step) -> bool:
        """True when the odometry step (3,) cannot be robot motion: a translation longer than ``max_step_d_m``
        (an odometry spike, or a reset far from the odometry origin). Everything else is motion: a robot may
        turn around between two stored scans, and logged odometry often arrives in bursts (the Intel log
        moves 0.5 m between scans 9 ms apart), so neither the size of a turn nor a speed computed from the
        stamps can tell a reset from motion; a reset near the origin is then a kidnap for the recovery."""
        return math.hypot(step[0], step[1]) > self.params.max_step_d_m

    def pending(self) -> np.ndarray:
        """Odometry motion (3,) since the last filter step, in the odometry frame of the reference."""
        return relative(self.reference, self.latest)

    def moved(self) -> bool:
        """True when the latest odometry differs from the reference."""
        return not np.array_equal(self.reference, self.latest)

    def due(self) -> bool:
        """True when the motion since the last filter step reaches the update thresholds."""
        d = self.pending()
        return math.hypot(d[0], d[1]) >= self.params.update_min_d_m or abs(d[2]) >= self.params.update_min_a_rad

    def advance(self) -> None:
        """The motion up to ``latest`` has been applied: it becomes the reference."""
        self.reference = self.latest
