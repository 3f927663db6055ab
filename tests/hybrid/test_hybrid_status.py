"""Status transitions of the hybrid localizer."""

import numpy as np

from hybridloc.hybrid import StatusMachine, StatusParams

TIGHT = np.diag([0.01, 0.01, 0.001])  # spread 0.14 m
BROAD = np.diag([1.0, 1.0, 0.1])  # spread 1.4 m


def test_status_transitions():
    s = StatusMachine(StatusParams(recovering_steps=3, converged_std_m=0.3))
    assert s.status == "uninitialized" and not s.initialized
    assert s.update(False, TIGHT) == "uninitialized"  # nothing happens before an initialization
    s.reinitialized()
    s.count_step()
    assert s.update(False, BROAD) == "recovering"  # broad and young
    s.count_step()
    assert s.update(True, TIGHT) == "recovering"  # converged but suspect
    assert s.update(False, TIGHT) == "tracking"  # converged, not suspect
    assert s.update(True, TIGHT) == "lost"
    assert s.update(False, BROAD) == "tracking"
    s.reinitialized()
    for _ in range(3):
        s.count_step()
    assert s.update(False, BROAD) == "tracking"  # recovering_steps passed
