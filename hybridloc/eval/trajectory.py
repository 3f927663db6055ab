"""Recovery metrics of a trajectory (pure functions, no plotting, no file formats).

The per-step errors they take come from :func:`hybridloc.stats.pose_errors` (DESIGN.md section 4.4:
position error in m, orientation error |atan2(sin Δθ, cos Δθ)| in degrees).

Recovery after a kidnap (section 4.4 and issue 6): a kidnap at step k is *recovered* at the first
step r >= k at which the error falls below ``pos_tol_m`` and ``yaw_tol_deg`` and stays there for
``hold_s`` seconds, provided r - k is within ``budget_s``. Time to recover is t[r] - t[k].
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

__all__ = [
    "RecoveryEvent",
    "recovery_events",
    "first_correct_time",
    "good_mask",
]


def good_mask(pos_err, yaw_err_deg, pos_tol_m: float = 0.5, yaw_tol_deg: float = 10.0) -> np.ndarray:
    """(N,) bool: steps whose error is below both tolerances."""
    return (np.asarray(pos_err) < pos_tol_m) & (np.asarray(yaw_err_deg) < yaw_tol_deg)


@dataclass
class RecoveryEvent:
    """One kidnap and what followed it.

    Attributes:
        step: index of the first step after the teleport.
        t_kidnap: its time (s).
        recovered: whether the estimate was correct and stayed so for ``hold_s`` within the budget.
        time_to_recover_s: seconds from the kidnap to the start of the correct stretch (NaN if not).
        error_after_m: mean position error over the held stretch (NaN if not recovered).
    """

    step: int
    t_kidnap: float
    recovered: bool
    time_to_recover_s: float
    error_after_m: float

    def to_dict(self) -> dict:
        return asdict(self)


def _held_from(good: np.ndarray, t: np.ndarray, start: int, stop: int, hold_s: float) -> int:
    """First index r in [start, stop) such that every step in [t[r], t[r] + hold_s] is good (-1 if none).

    The window must fit before ``stop`` (the next kidnap or the end of the run).
    """
    r = start
    while r < stop:
        if not good[r]:
            r += 1
            continue
        e = r  # last index of this good run before stop
        while e + 1 < stop and good[e + 1]:
            e += 1
        if t[e] - t[r] >= hold_s - 1e-9:
            return r
        r = e + 1
    return -1


def recovery_events(t, pos_err, yaw_err_deg, kidnap_steps, budget_s: float = 10.0, hold_s: float = 2.0,
                    pos_tol_m: float = 0.5, yaw_tol_deg: float = 10.0) -> list[RecoveryEvent]:
    """Evaluate every kidnap (step indices, increasing) of one run.

    Args:
        t: (N,) step times (s), increasing.
        pos_err, yaw_err_deg: (N,) errors from :func:`pose_errors`.
        kidnap_steps: indices of the first step after each teleport.
    """
    t = np.asarray(t, dtype=np.float64)
    good = good_mask(pos_err, yaw_err_deg, pos_tol_m, yaw_tol_deg)
    ks = list(kidnap_steps)
    out = []
    for n, k in enumerate(ks):
        stop = ks[n + 1] if n + 1 < len(ks) else len(t)
        r = _held_from(good, t, k, stop, hold_s)
        if r >= 0 and t[r] - t[k] <= budget_s:
            held = (t >= t[r]) & (t < t[r] + hold_s)
            held[:r] = False
            out.append(RecoveryEvent(int(k), float(t[k]), True, float(t[r] - t[k]),
                                     float(np.mean(np.asarray(pos_err)[held]))))
        else:
            out.append(RecoveryEvent(int(k), float(t[k]), False, float("nan"), float("nan")))
    return out


def first_correct_time(t, pos_err, yaw_err_deg, hold_s: float = 2.0, pos_tol_m: float = 0.5,
                       yaw_tol_deg: float = 10.0) -> float:
    """Seconds from the first step to the first estimate that is correct and stays so for hold_s (NaN if never)."""
    t = np.asarray(t, dtype=np.float64)
    good = good_mask(pos_err, yaw_err_deg, pos_tol_m, yaw_tol_deg)
    r = _held_from(good, t, 0, len(t), hold_s)
    return float(t[r] - t[0]) if r >= 0 else float("nan")
