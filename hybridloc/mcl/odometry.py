"""The filter's odometry bookkeeping: validated odometry, jumps, and the update thresholds.

The MCL moves its particles by the odometry travelled since its last filter step (``reference`` ->
``latest``) and runs a filter step only when that exceeds ``update_min_d_m`` or ``update_min_a_rad``
(amcl's ``update_min_d`` / ``update_min_a``). A single odometry step longer than ``max_step_d_m`` or
turning more than ``max_step_a_rad`` is a jump: it is dropped with the motion not yet applied.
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

        ``flag(name)`` reports ``odom_invalid`` (NaN / inf / beyond 1e9 m: ignored) and ``odom_jump``
        (the step is not applied; later steps are relative to the new odometry). InputError if ``odom``
        is not 3 numbers.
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
        step = relative(self.latest, o)
        mp = self.params
        if math.hypot(step[0], step[1]) > mp.max_step_d_m or abs(step[2]) > mp.max_step_a_rad:
            flag("odom_jump")
            # drop the jump and the motion not yet applied (below update_min_d / update_min_a);
            # re-anchoring through compose(o, inverse(pending)) loses metres to cancellation at large |o|
            self.reference = o
        self.latest = o
        return True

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
