"""The hybrid localizer's status: ``uninitialized`` -> ``recovering`` -> ``tracking`` <-> ``lost``.

* ``uninitialized`` until the first accepted network pose (or a call of ``initialize``);
* ``recovering`` after each (re-)initialization, until the estimate is not suspect and either
  ``recovering_steps`` steps have passed or the particle spread is below ``converged_std_m``;
* then ``lost`` while the lost detector finds the estimate suspect and no network hypothesis passed the
  switch check, ``tracking`` otherwise.
"""

from __future__ import annotations

import math

import numpy as np

from hybridloc.hybrid.params import StatusParams

__all__ = ["STATUSES", "StatusMachine", "position_spread"]

STATUSES = ("uninitialized", "tracking", "lost", "recovering")


def position_spread(cov: np.ndarray) -> float:
    """The position spread (m) of an estimate's covariance (3, 3): sqrt(var x + var y)."""
    return math.sqrt(max(float(cov[0, 0] + cov[1, 1]), 0.0))


class StatusMachine:
    """The status and the steps since the last (re-)initialization."""

    def __init__(self, params: StatusParams):
        self.params = params
        self.status = "uninitialized"
        self.steps_since_init = 0

    @property
    def initialized(self) -> bool:
        return self.status != "uninitialized"

    def reinitialized(self) -> None:
        """The particles were just (re-)initialized."""
        self.status = "recovering"
        self.steps_since_init = 0

    def count_step(self) -> None:
        """One more filter step since the last (re-)initialization."""
        self.steps_since_init += 1

    def update(self, suspect: bool, cov: np.ndarray) -> str:
        """The status after a step whose estimate (covariance (3, 3)) is ``suspect`` or not."""
        if self.status == "recovering":
            if not suspect and (self.steps_since_init >= self.params.recovering_steps
                                or position_spread(cov) < self.params.converged_std_m):
                self.status = "tracking"
        elif self.status != "uninitialized":
            self.status = "lost" if suspect else "tracking"
        return self.status
