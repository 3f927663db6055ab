"""Resamplers (systematic, stratified, residual, multinomial); the log-weight arithmetic is in
:mod:`hybridloc.mcl.weights` (re-exported here).

Every resampler takes non-negative weights (N,) (normalized or not) or, through :func:`resample`,
log-weights, plus a caller-provided ``numpy.random.Generator``, and returns indices (M,) int64 into
the particles. The ``*_from_uniforms`` variants take the uniforms explicitly; with the uniforms that
filterpy draws they reproduce ``filterpy.monte_carlo`` (tests/mcl/test_resampling.py).

Round-off guard (filterpy PR #186): the cumulative sum is divided by its last element, its last
element is then forced to exactly 1 and every index is clipped to [0, N-1], so no uniform can fall
past the end. A zero-weight particle is never selected (searches take the first cumulative sum
strictly above the position). Weights that sum to zero, or are not finite, fall back to uniform
weights (the caller records the condition).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hybridloc.errors import InputError
from hybridloc.mcl.kld import kld_resample
from hybridloc.mcl.weights import effective_sample_size, normalize_log_weights, normalize_weights
from hybridloc.threadchoice import ThreadChoice

__all__ = [
    "resample_set",
    "normalize_log_weights",
    "normalize_weights",
    "effective_sample_size",
    "systematic_resample",
    "stratified_resample",
    "residual_resample",
    "multinomial_resample",
    "systematic_from_uniforms",
    "stratified_from_uniforms",
    "residual_from_uniforms",
    "multinomial_from_uniforms",
    "resample",
    "RESAMPLERS",
]


def _checked_weights(weights) -> np.ndarray:
    """Weights (N,) float64, N >= 1 and none negative (InputError otherwise)."""
    w = np.asarray(weights, dtype=np.float64).reshape(-1)
    if w.shape[0] == 0:
        raise InputError("weights: need at least one particle to resample")
    if np.any(w < 0):
        raise InputError("weights: must be non-negative (pass log-weights to resample())")
    return w


def _cdf(weights) -> np.ndarray:
    w = _checked_weights(weights)
    top = w.max()
    if np.isfinite(top) and top > 0:
        w = w / top  # scale first: a cumulative sum of huge weights must not overflow to inf
    c = np.cumsum(w)
    total = c[-1]
    if not (np.isfinite(total) and total > 0):
        c = np.arange(1, w.shape[0] + 1, dtype=np.float64)
        total = c[-1]
    c = c / total
    c[-1] = 1.0
    return c


_BELOW_ONE = 1.0 - 2.0**-53


@nb.njit(cache=True, boundscheck=False)
def _merge_sorted(cdf, positions):
    """For sorted positions in [0, 1): first j with cdf[j] > position (clipped to N-1)."""
    n = cdf.shape[0]
    m = positions.shape[0]
    out = np.empty(m, dtype=np.int64)
    j = 0
    for i in range(m):
        p = min(positions[i], _BELOW_ONE)  # (u + k) / M can round up to exactly 1
        while j < n - 1 and cdf[j] <= p:
            j += 1
        out[i] = j
    return out


def _search(cdf, u):
    idx = np.searchsorted(cdf, np.minimum(u, _BELOW_ONE), side="right")
    return np.minimum(idx, cdf.shape[0] - 1).astype(np.int64)


def systematic_from_uniforms(weights, u0: float, n_out: int | None = None) -> np.ndarray:
    """Systematic (low-variance) resampling with positions (u0 + k) / M, u0 in [0, 1)."""
    cdf = _cdf(weights)
    m = cdf.shape[0] if n_out is None else int(n_out)
    positions = (float(u0) + np.arange(m)) / m
    return _merge_sorted(cdf, positions)


def stratified_from_uniforms(weights, u: np.ndarray) -> np.ndarray:
    """Stratified resampling with positions (u_k + k) / M for uniforms u (M,) in [0, 1)."""
    cdf = _cdf(weights)
    u = np.asarray(u, dtype=np.float64).reshape(-1)
    positions = (u + np.arange(u.shape[0])) / u.shape[0]
    return _merge_sorted(cdf, positions)


def multinomial_from_uniforms(weights, u: np.ndarray) -> np.ndarray:
    """Multinomial resampling: index of each uniform u (M,) in the cumulative sum."""
    return _search(_cdf(weights), np.asarray(u, dtype=np.float64).reshape(-1))


def _residual_copies(weights, n_out: int | None = None) -> np.ndarray:
    """Residual copies floor(M w_i) (N,) int64, normalized weights (N,) and M."""
    w = np.asarray(weights, dtype=np.float64).reshape(-1)
    cdf = _cdf(w)  # validates; uniform fallback for a zero / non-finite sum
    wn = np.diff(cdf, prepend=0.0)
    m = w.shape[0] if n_out is None else int(n_out)
    return np.floor(m * wn).astype(np.int64), wn, m


def residual_from_uniforms(weights, u: np.ndarray, n_out: int | None = None) -> np.ndarray:
    """Residual resampling (Liu & Chen 1998): floor(M w_i) copies, then multinomial on the residuals.

    ``u`` holds at least ``M - Σ floor(M w_i)`` uniforms; the first ones are used. Unlike
    ``filterpy.monte_carlo.residual_resample``, the residual is M·w - floor(M·w) (filterpy subtracts
    the copies from w itself, which makes residuals negative).
    """
    copies, wn, m = _residual_copies(weights, n_out)
    det = np.repeat(np.arange(wn.shape[0], dtype=np.int64), copies)
    k = m - det.shape[0]
    if k <= 0:
        return det[:m]
    res = np.maximum(m * wn - copies, 0.0)
    u = np.asarray(u, dtype=np.float64).reshape(-1)
    if u.shape[0] < k:
        raise InputError(f"residual_from_uniforms: need {k} uniforms, got {u.shape[0]}")
    return np.concatenate([det, _search(_cdf(res), u[:k])])


def systematic_resample(weights, rng: np.random.Generator, n_out: int | None = None) -> np.ndarray:
    """Systematic resampling (PR table 4.4, low-variance sampler): indices (M,) sorted."""
    return systematic_from_uniforms(weights, rng.random(), n_out)


def stratified_resample(weights, rng: np.random.Generator, n_out: int | None = None) -> np.ndarray:
    """Stratified resampling: one uniform per stratum [k/M, (k+1)/M); indices (M,) sorted."""
    m = len(weights) if n_out is None else int(n_out)
    return stratified_from_uniforms(weights, rng.random(m))


def multinomial_resample(weights, rng: np.random.Generator, n_out: int | None = None) -> np.ndarray:
    """Multinomial (independent draws) resampling: indices (M,)."""
    m = len(weights) if n_out is None else int(n_out)
    return multinomial_from_uniforms(weights, rng.random(m))


def residual_resample(weights, rng: np.random.Generator, n_out: int | None = None) -> np.ndarray:
    """Residual resampling: indices (M,)."""
    m = len(weights) if n_out is None else int(n_out)
    return residual_from_uniforms(weights, rng.random(m), m)


RESAMPLERS = {
    "systematic": systematic_resample,
    "stratified": stratified_resample,
    "residual": residual_resample,
    "multinomial": multinomial_resample,
}


def resample(log_weights, rng: np.random.Generator, method: str = "systematic",
             n_out: int | None = None) -> np.ndarray:
    """Resample from log-weights (N,): indices (M,) int64 in [0, N). All -inf -> uniform."""
    if method not in RESAMPLERS:
        raise InputError(f"resampling method must be one of {sorted(RESAMPLERS)}, got {method!r}")
    lw, _ = normalize_log_weights(log_weights)
    return RESAMPLERS[method](np.exp(lw), rng, n_out)


@nb.njit(cache=True, boundscheck=False)
def _systematic_cdf(w):
    """The CDF (N,) of :func:`systematic_from_uniforms`: weights scaled by their maximum, a sequential cumulative
    sum divided by its total, the last entry 1 (uniform when the total is not finite and positive)."""
    n = w.shape[0]
    top = w[0]
    for i in range(1, n):
        if w[i] > top:
            top = w[i]
    scale = math.isfinite(top) and top > 0.0
    c = np.empty(n)
    acc = 0.0
    for i in range(n):
        acc += w[i] / top if scale else w[i]
        c[i] = acc
    total = c[n - 1]
    if not (math.isfinite(total) and total > 0.0):
        for i in range(n):
            c[i] = float(i + 1)
        total = float(n)
    for i in range(n):
        c[i] = c[i] / total
    c[n - 1] = 1.0
    return c


def systematic_gather(w, u0, poses, out):
    """Systematic resampling fused with the gather: ``out[k] = poses[j_k]`` (M, 3) for the positions
    (u0 + k) / M, in place, with no N-sized temporary but the CDF. The arithmetic is that of
    :func:`systematic_from_uniforms` step for step (weights scaled by their maximum, a sequential cumulative
    sum, divided by its total, the last entry 1; uniform when the total is not finite and positive), so the
    indices are the same bit for bit. ``w`` (N,) must be >= 0 (the localizer's exp of normalized log-weights).
    The merge runs over fixed chunks of the particles, serial or parallel as measured (:data:`GATHER_THREADS`)."""
    n = w.shape[0]
    c = _systematic_cdf(w)
    poses = np.ascontiguousarray(poses, dtype=np.float64)
    GATHER_THREADS.run(n, _merge_serial, _merge_parallel, c, float(u0), poses, out)


@nb.njit(cache=True, inline="always")
def _count_below(cj, u0, m):
    """K(cj) = #{k in [0, m): p_k < cj}, p_k = min((u0 + k) / m, 1 - 2^-53): ceil(cj m - u0), checked against
    p_k itself only where cj m - u0 lies within 1e-6 of an integer (where rounding could move it)."""
    t = cj * float(m) - u0
    kj = min(max(int(math.ceil(t)), 0), m)
    if abs(t - math.floor(t + 0.5)) < 1e-6:
        while kj > 0 and min((u0 + (kj - 1)) / m, _BELOW_ONE) >= cj:
            kj -= 1
        while kj < m and min((u0 + kj) / m, _BELOW_ONE) < cj:
            kj += 1
    return kj


@nb.njit(cache=True, boundscheck=False)
def _merge_chunk(c, u0, poses, out, ja, jb):
    """Particles ja..jb-1 of the merge: particle j takes the outputs K(c[j-1]) .. K(c[j]) - 1 (the last particle
    all that remain). Its pose is written to out[k] and out[k + 1] whatever its count (a later particle of the
    chunk overwrites what is not its own; nothing past the chunk's last output is written) and to the rest in a
    loop: no branch per output, so the merge does not stall on mispredictions (1.33 -> 0.93 ms at 100k)."""
    n, m = c.shape[0], out.shape[0]
    k = 0 if ja == 0 else _count_below(c[ja - 1], u0, m)
    end = m if jb == n else _count_below(c[jb - 1], u0, m)
    cc, pp = c[ja:jb], poses[ja:jb]  # slices looped from 0 (no wrap-around check per access)
    for q in range(cc.shape[0]):
        kj = m if ja + q == n - 1 else _count_below(cc[q], u0, m)
        x0, x1, x2 = pp[q, 0], pp[q, 1], pp[q, 2]
        if k < end:
            out[k, 0], out[k, 1], out[k, 2] = x0, x1, x2
        if k + 1 < end:
            out[k + 1, 0], out[k + 1, 1], out[k + 1, 2] = x0, x1, x2
        for r in range(k + 2, kj):
            out[r, 0], out[r, 1], out[r, 2] = x0, x1, x2
        k = kj


_MERGE_CHUNKS = 8  # fixed chunks of particles: each output is written by its own particle's chunk only


@nb.njit(cache=True)
def _merge_serial(c, u0, poses, out):
    n = c.shape[0]
    for q in range(_MERGE_CHUNKS):
        _merge_chunk(c, u0, poses, out, q * n // _MERGE_CHUNKS, (q + 1) * n // _MERGE_CHUNKS)


@nb.njit(cache=True, parallel=True)
def _merge_parallel(c, u0, poses, out):
    """Multi-threaded twin of :func:`_merge_serial`: the chunks write disjoint outputs (the same result)."""
    n = c.shape[0]
    for q in nb.prange(_MERGE_CHUNKS):
        _merge_chunk(c, u0, poses, out, q * n // _MERGE_CHUNKS, (q + 1) * n // _MERGE_CHUNKS)


#: the measured serial / parallel choice of the systematic merge (from 20k particles)
GATHER_THREADS = ThreadChoice("systematic merge", floor=20_000)


def resample_set(poses: np.ndarray, weights: np.ndarray, rng: np.random.Generator, method: str, n_out: int,
                 kld=None, inject_probability: float = 0.0, sample_free=None,
                 out: np.ndarray | None = None) -> tuple[np.ndarray, int]:
    """One resampling of a particle set: the new poses and how many of them were injected.

    Args:
        poses: (N, 3) particles; weights: (N,) their weights (normalized or not).
        method: a name of :data:`RESAMPLERS`; n_out: the count without KLD sampling.
        kld: :class:`~hybridloc.mcl.params.KLDParams` to adapt the count (Fox 2003 table 1, independent draws one
            at a time: :func:`~hybridloc.mcl.kld.kld_resample`; ``method`` is not used then), or None.
        inject_probability: augmented MCL (PR table 8.3): each new particle is replaced with this
            probability by ``sample_free(k) -> (k, 3)`` uniform free-space poses.
        out: a buffer (not ``poses``) the systematic resampler without KLD writes into (:func:`systematic_gather`:
            the draws and particles of ``poses[systematic_resample(...)]``) and returns as the new poses; a new
            one is made unless it is a C-contiguous float64 (n_out, 3) array.
    """
    pick = RESAMPLERS[method]
    if kld is None and method == "systematic":
        w = np.ascontiguousarray(_checked_weights(weights))
        if out is None or not (out.shape == (int(n_out), 3) and out.dtype == np.float64 and out.flags.c_contiguous):
            out = np.empty((int(n_out), 3))
        systematic_gather(w, float(rng.random()), np.ascontiguousarray(poses, dtype=np.float64), out)
        res = out
    elif kld is not None:
        res = kld_resample(poses, _checked_weights(weights), rng, kld)
    else:
        res = poses[pick(weights, rng, n_out)]
    injected = int(rng.binomial(res.shape[0], inject_probability)) if inject_probability > 0 else 0
    if injected:
        where = rng.choice(res.shape[0], size=injected, replace=False)
        res[where] = sample_free(injected)
    return res, injected
