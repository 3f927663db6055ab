"""What :class:`~hybridloc.hybrid.HybridLocalizer` returns each step: the MCL's estimate plus what the network said."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hybridloc.mcl import Estimate

__all__ = ["HybridEstimate", "network_fields", "report", "uninitialized_estimate"]


@dataclass
class HybridEstimate(Estimate):
    """An :class:`~hybridloc.mcl.Estimate` plus what the network said this step.

    Attributes:
        network_pose: (3,) the network's pose* this step, or None if the network did not run.
        network_accepted: whether the gate accepted it.
        u_p, u_q: the network's uncertainties (m², (cos, sin)-variance), NaN if it did not run.
    """

    network_pose: np.ndarray | None = None
    network_accepted: bool = False
    u_p: float = float("nan")
    u_q: float = float("nan")


def network_fields(net) -> dict:
    """The :class:`HybridEstimate` fields of a step's :class:`~hybridloc.hybrid.NetworkOutput` (or None)."""
    pred = None if net is None else net.prediction
    return {"network_pose": None if pred is None else np.asarray(pred.pose, dtype=np.float64),
            "network_accepted": bool(net is not None and net.accepted),
            "u_p": float("nan") if pred is None else float(pred.u_p),
            "u_q": float("nan") if pred is None else float(pred.u_q)}


def report(est: Estimate, status: str, reason: str | None, net, flags, timings: dict, stamp) -> HybridEstimate:
    """The step's estimate with the localizer's ``status`` and ``reason``, the step's ``flags`` added to the
    filter's, ``timings`` (ms) and the network's fields."""
    return HybridEstimate(**{**est.__dict__, "status": status, "reason": reason,
                             "flags": tuple(sorted(set(est.flags) | set(flags))), "timings_ms": timings,
                             "stamp": stamp}, **network_fields(net))


def uninitialized_estimate(bounds, reason: str | None, net, flags, timings: dict, stamp) -> HybridEstimate:
    """The estimate before any initialization: the network's pose if it ran (else the map's centre) with a
    covariance as wide as the map (``bounds`` (x0, y0, x1, y1), m), status ``uninitialized``."""
    x0, y0, x1, y1 = bounds
    pred = None if net is None else net.prediction
    pose = np.array([(x0 + x1) / 2, (y0 + y1) / 2, 0.0]) if pred is None else np.asarray(pred.pose, float)
    cov = np.diag([((x1 - x0) / 2) ** 2, ((y1 - y0) / 2) ** 2, math.pi**2])
    timings["total_ms"] = sum(timings.values())
    return HybridEstimate(pose=pose, cov=cov, status="uninitialized", n_particles=0, ess=0.0, fit=0.0, reason=reason,
                          flags=tuple(sorted(set(flags))), timings_ms=timings, stamp=stamp, **network_fields(net))
