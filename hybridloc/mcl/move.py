"""Resample-move on the last scan (Gilks & Berzuini 2001): Metropolis–Hastings moves of the particles.

After a (re-)initialization the cloud sits around a rough hypothesis; random-walk MH steps whose
target is the scan likelihood let it climb to the scan's optimum within a few frames instead of
diffusing there by motion noise. The target leaves out the motion prior, so it is meant for the
steps after a (re-)initialization, not for steady tracking.
"""

from __future__ import annotations

import numpy as np

from hybridloc.geometry import wrap_angle

__all__ = ["metropolis_moves", "log_lik_of_copies", "resample_move"]


def log_lik_of_copies(parents: np.ndarray, idx: np.ndarray, log_lik) -> np.ndarray:
    """``log_lik(parents[idx])`` (M,) evaluated once per distinct index: a resampled set holds few distinct
    particles after a sharp scan, so this costs one evaluation of those, not of all M copies. ``idx`` (M,) is
    sorted (the systematic and stratified resamplers' output) or not; the values are those of the full
    evaluation bit for bit (the kernels compute each pose on its own)."""
    uniq, inv = np.unique(idx, return_inverse=True)
    return log_lik(parents[uniq])[inv.reshape(-1)]


def metropolis_moves(poses: np.ndarray, log_lik, free, rng: np.random.Generator, iterations: int,
                     step_std: np.ndarray, ll: np.ndarray | None = None) -> int:
    """``iterations`` random-walk MH steps per particle, in place.

    Args:
        poses: (N, 3) equally weighted particles, moved in place.
        log_lik: ``log_lik(poses (M, 3)) -> (M,)``, the target's log-density (the scan log-likelihood).
        free: ``free(xy (M, 2)) -> (M,) bool``; a proposal off free space is refused.
        rng: the localizer's generator.
        iterations: MH steps per particle.
        step_std: (3,) std of the Gaussian steps (m, m, rad).
        ll: ``log_lik(poses)`` when the caller has it already (N,), e.g. from the distinct poses of a
            resampled set (:func:`log_lik_of_copies`); updated in place.

    Returns:
        the number of accepted moves.
    """
    n = poses.shape[0]
    ll = log_lik(poses) if ll is None else ll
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


def resample_move(poses: np.ndarray, weights: np.ndarray, pick, rng: np.random.Generator, log_lik, free,
                  iterations: int, step_std: np.ndarray) -> tuple[np.ndarray, int]:
    """Resample poses (N, 3) by ``weights`` (N,) with ``pick(weights, rng, N) -> indices`` (a resampler of
    :mod:`hybridloc.mcl.resampling`), then :func:`metropolis_moves` on the copies (their first target values from
    :func:`log_lik_of_copies`). Returns the new poses (N, 3) and the number of accepted moves."""
    idx = pick(weights, rng, poses.shape[0])
    ll = log_lik_of_copies(poses, idx, log_lik)
    out = np.ascontiguousarray(poses[idx])
    return out, metropolis_moves(out, log_lik, free, rng, iterations, step_std, ll=ll)
