"""Resample-move on the last scan (Gilks & Berzuini 2001): Metropolis–Hastings moves of the particles.

After a (re-)initialization the cloud sits around a rough hypothesis; random-walk MH steps whose
target is the scan likelihood let it climb to the scan's optimum within a few frames instead of
diffusing there by motion noise. The target leaves out the motion prior, so it is meant for the
steps after a (re-)initialization, not for steady tracking.
"""

from __future__ import annotations

import numpy as np

from hybridloc.geometry import wrap_angle

__all__ = ["metropolis_moves"]


def metropolis_moves(poses: np.ndarray, log_lik, free, rng: np.random.Generator, iterations: int,
                     step_std: np.ndarray) -> int:
    """``iterations`` random-walk MH steps per particle, in place.

    Args:
        poses: (N, 3) equally weighted particles, moved in place.
        log_lik: ``log_lik(poses (M, 3)) -> (M,)``, the target's log-density (the scan log-likelihood).
        free: ``free(xy (M, 2)) -> (M,) bool``; a proposal off free space is refused.
        rng: the localizer's generator.
        iterations: MH steps per particle.
        step_std: (3,) std of the Gaussian steps (m, m, rad).

    Returns:
        the number of accepted moves.
    """
    n = poses.shape[0]
    ll = log_lik(poses)
    accepted = 0
    for _ in range(int(iterations)):
        prop = poses + rng.standard_normal(poses.shape) * step_std
        prop[:, 2] = wrap_angle(prop[:, 2])
        ll_p = log_lik(prop)
        ok = (np.log(rng.random(n)) < ll_p - ll) & free(prop[:, :2])
        poses[ok] = prop[ok]
        ll[ok] = ll_p[ok]
        accepted += int(ok.sum())
    return accepted
