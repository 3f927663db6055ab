"""Log-weight arithmetic of the particle filter: log-sum-exp normalization, the fused one-pass normalization a
filter step uses (weights, log total and ESS together), the effective sample size, and the fused sums of
exp(log_w + β log_lik) that the tempering's ESS (:mod:`hybridloc.mcl.anneal`) and augmented MCL's average
likelihood (:func:`log_sum_exp2`) take without an N-sized temporary.

:func:`normalize_weights` runs over eight fixed chunks of the particles, its sums added chunk by chunk in order,
so its serial and parallel builds give the same bits and :data:`NORMALIZE_THREADS` picks by timing.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hybridloc.threadchoice import ThreadChoice
from hybridloc.vecmath import exp_join, exp_split

__all__ = ["normalize_log_weights", "normalize_weights", "effective_sample_size", "tempered_exp_sums", "log_sum_exp2",
           "NORMALIZE_THREADS"]


def normalize_log_weights(log_weights: np.ndarray) -> tuple[np.ndarray, float]:
    """Log-sum-exp normalization: (log w - logsumexp(log w), logsumexp(log w)).

    NaN and +inf log-weights (never produced by a likelihood) count as -inf. If every weight
    is -inf the result is uniform (-log N each) and the returned total is -inf, which callers
    report as 'all_weights_-inf'.
    """
    lw = np.asarray(log_weights, dtype=np.float64)
    n = lw.shape[0]
    if n == 0:
        return lw.copy(), -np.inf
    lw = np.where(np.isnan(lw) | (lw == np.inf), -np.inf, lw) if not np.all(np.isfinite(lw)) else lw
    m = float(np.max(lw))
    if m == -np.inf:
        return np.full(n, -np.log(n)), -np.inf
    with np.errstate(over="ignore"):  # e.g. -1e308 - 1e308 -> -inf, which is the right answer
        d = lw - m  # subtract the max first: lw - total loses the small differences when |m| is huge
        log_z = float(np.log(np.sum(np.exp(d))))
        return d - log_z, m + log_z


#: :func:`normalize_weights` runs over this many fixed chunks of the particles, its two sums added chunk by chunk
#: in order: the serial and the parallel build give the same bits, whatever the thread count
_NORM_CHUNKS = 8
_NORM_FLAGS = {"nsz", "contract"}


# The chunk functions take their chunk as slices and loop from 0: numba checks an index that could be negative
# (a loop from lo) for wrap-around on every access, which keeps these loops from vectorizing (2.4x slower).
@nb.njit(cache=True, boundscheck=False, fastmath=_NORM_FLAGS)
def _chunk_top(lw):
    """The largest log-weight of lw (NaN and +inf skipped; none: -inf)."""
    m = -math.inf
    for i in range(lw.shape[0]):
        v = lw[i]
        if v > m and v != math.inf:  # NaN compares false
            m = v
    return m


@nb.njit(cache=True, boundscheck=False, fastmath=_NORM_FLAGS)
def _chunk_exp(lw, top, out_lw, out_w):
    """out_w = exp(lw - top) (0 for NaN, ±inf and under e^-708; ``out_lw`` is scratch); returns their sum."""
    for i in range(lw.shape[0]):
        out_w[i], out_lw[i] = exp_split(min(max(lw[i] - top, -708.0), 0.0))  # NaN: max gives -708
    exp_join(out_w, out_lw, lw.shape[0])
    acc = 0.0
    for i in range(lw.shape[0]):
        d = lw[i] - top
        e = out_w[i] if d >= -708.0 and d <= 0.0 else 0.0  # NaN, +inf and -inf fail the test
        out_w[i] = e
        acc += e
    return acc


@nb.njit(cache=True, boundscheck=False, fastmath=_NORM_FLAGS)
def _chunk_final(lw, top, log_z, inv, out_lw, out_w):
    """The normalized log-weights and weights of lw; returns the sum of the weights' squares."""
    sq = 0.0
    for i in range(lw.shape[0]):
        v = lw[i]
        out_lw[i] = (v - top) - log_z if v == v and v != math.inf else -math.inf
        wi = out_w[i] * inv
        out_w[i] = wi
        sq += wi * wi
    return sq


@nb.njit(cache=True, boundscheck=False)
def _norm_chunk(lw, out_lw, out_w, lo, hi, stage, top, log_z, inv):
    """Stage 0 (the largest log-weight), 1 (the exp and its sum) or 2 (the normalized values and the sum of
    the squared weights) of the normalization on particles lo..hi-1: the chunk's partial."""
    if stage == 0:
        return _chunk_top(lw[lo:hi])
    if stage == 1:
        return _chunk_exp(lw[lo:hi], top, out_lw[lo:hi], out_w[lo:hi])
    return _chunk_final(lw[lo:hi], top, log_z, inv, out_lw[lo:hi], out_w[lo:hi])


@nb.njit(cache=True, boundscheck=False)
def _norm_stage(lw, out_lw, out_w, stage, top, log_z, inv, part):
    """Stage ``stage`` of :func:`_norm_chunk` over the fixed chunks, one thread: the partials into part (C,)."""
    n, c = lw.shape[0], part.shape[0]
    for k in range(c):
        part[k] = _norm_chunk(lw, out_lw, out_w, k * n // c, (k + 1) * n // c, stage, top, log_z, inv)


@nb.njit(cache=True, boundscheck=False, parallel=True)
def _norm_stage_parallel(lw, out_lw, out_w, stage, top, log_z, inv, part):
    """Multi-threaded twin of :func:`_norm_stage` (the same chunks by the same function: bit-identical)."""
    n, c = lw.shape[0], part.shape[0]
    for k in nb.prange(c):
        part[k] = _norm_chunk(lw, out_lw, out_w, k * n // c, (k + 1) * n // c, stage, top, log_z, inv)


def _normalize_with(stage_fn, lw, out_lw, out_w) -> tuple[float, float]:
    """The three stages of :func:`normalize_weights` by ``stage_fn`` (serial or parallel), the partials combined
    in chunk order; returns (log total, ESS)."""
    n = lw.shape[0]
    part = np.empty(_NORM_CHUNKS)
    stage_fn(lw, out_lw, out_w, 0, 0.0, 0.0, 0.0, part)
    top = max(part.tolist())
    if top == -math.inf:
        out_lw[:] = -math.log(n)
        out_w[:] = 1.0 / n
        return -math.inf, float(n)
    stage_fn(lw, out_lw, out_w, 1, top, 0.0, 0.0, part)
    acc = sum(part.tolist())  # left to right, in chunk order
    log_z = math.log(acc)
    stage_fn(lw, out_lw, out_w, 2, top, log_z, 1.0 / acc, part)
    return top + log_z, 1.0 / sum(part.tolist())


def _normalize_kernel(lw, out_lw, out_w):
    """:func:`normalize_weights`' work on one thread (NaN and +inf count as -inf); returns (log total, ESS).

    The exp is :mod:`hybridloc.vecmath`'s (a loop the compiler vectorizes: 0.8 -> 0.3 ms at 100k particles),
    with ``out_lw`` as its scratch; a weight more than 708 nats below the largest (under 1e-307 of it) is 0."""
    return _normalize_with(_norm_stage, lw, out_lw, out_w)


def _normalize_kernel_parallel(lw, out_lw, out_w):
    """Multi-threaded twin of :func:`_normalize_kernel` (bit-identical)."""
    return _normalize_with(_norm_stage_parallel, lw, out_lw, out_w)


#: the measured serial / parallel choice of the weight normalization (from 20k particles; below, one thread)
NORMALIZE_THREADS = ThreadChoice("weight normalization", floor=20_000)


def normalize_weights(log_weights: np.ndarray) -> tuple[np.ndarray, float, np.ndarray, float]:
    """One pass over the particles for what a filter step needs of its weights: (normalized log-weights (N,),
    log of their total before normalizing, the weights (N,) summing to 1, ESS = 1 / Σ w²), numba.

    The same rules as :func:`normalize_log_weights` (NaN and +inf count as -inf; all -inf: uniform with total
    -inf), to float64 round-off of its results (the sums run over eight fixed chunks added in order, NumPy's
    pairwise); held to it and to :func:`effective_sample_size` in tests/mcl/test_mcl_resampling.py. One thread
    or two as measured (:data:`NORMALIZE_THREADS`; the same bits either way). An empty set gives ESS 0."""
    lw = np.ascontiguousarray(log_weights, dtype=np.float64)
    n = lw.shape[0]
    if n == 0:
        return lw.copy(), -np.inf, np.empty(0), 0.0
    out_lw, out_w = np.empty(n), np.empty(n)
    total, ess = NORMALIZE_THREADS.run(n, _normalize_kernel, _normalize_kernel_parallel, lw, out_lw, out_w)
    return out_lw, float(total), out_w, float(ess)


def effective_sample_size(log_weights: np.ndarray) -> float:
    """ESS = 1 / Σ w_i² of the normalized weights (between 1 and N); 0 for an empty set."""
    lw, _ = normalize_log_weights(log_weights)
    if lw.shape[0] == 0:
        return 0.0
    return float(1.0 / np.sum(np.exp(2.0 * lw)))


_BLOCK = 512  # particles per block of the exp scratch


@nb.njit(cache=True, inline="always")
def _tempered(log_w, log_lik, beta, i):
    """log_w + β log_lik of particle i; β = 0 gives log_w alone (0 · -inf is not a weight)."""
    return log_w[i] + beta * log_lik[i] if beta != 0.0 else log_w[i]


@nb.njit(cache=True, boundscheck=False, fastmath={"nsz", "contract"})
def tempered_exp_sums(log_w, log_lik, beta):
    """(m, Σ e, Σ e²) of e = exp(log_w + β log_lik - m) over all (N,) particles, m the largest exponent (-inf:
    all -inf, then the sums are 0). The exp is :mod:`hybridloc.vecmath`'s, in blocks of 512 taken as slices
    looped from 0 (an index from an offset pays numba's wrap-around check); a weight under e^-708 of the
    largest counts 0. NaN exponents are skipped by the maximum and count 0."""
    n = log_w.shape[0]
    m = -np.inf
    for i in range(n):
        v = _tempered(log_w, log_lik, beta, i)
        if v > m:
            m = v
    if m == -np.inf:
        return m, 0.0, 0.0
    a = np.empty(_BLOCK)
    p = np.empty(_BLOCK)
    s1 = 0.0
    s2 = 0.0
    for b0 in range(0, n, _BLOCK):
        lw, ll = log_w[b0:b0 + _BLOCK], log_lik[b0:b0 + _BLOCK]
        nb_ = lw.shape[0]
        for j in range(nb_):
            t = _tempered(lw, ll, beta, j) - m
            a[j], p[j] = exp_split(min(max(t, -708.0), 0.0))
        exp_join(a, p, nb_)
        for j in range(nb_):
            t = _tempered(lw, ll, beta, j) - m
            e = a[j] if t >= -708.0 else 0.0
            s1 += e
            s2 += e * e
    return m, s1, s2


def log_sum_exp2(log_w: np.ndarray, log_lik: np.ndarray) -> float:
    """log Σ exp(log_w + log_lik) over (N,) arrays (-inf when every term is -inf), in one fused numba pass (no
    N-sized temporary; augmented MCL's average likelihood: 2.6 ms with ``np.logaddexp.reduce`` at 100k)."""
    lw = np.ascontiguousarray(log_w, dtype=np.float64)
    ll = np.ascontiguousarray(log_lik, dtype=np.float64)
    m, s1, _ = tempered_exp_sums(lw, ll, 1.0)
    return float(m + math.log(s1)) if m != -np.inf else -math.inf
