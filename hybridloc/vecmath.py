"""Elementary functions written out so that LLVM can vectorize the loops that call them (issue 18).

numba compiles ``math.sin`` / ``math.cos`` / ``math.exp`` to calls into the C library: one call per element,
about 10-20 ns each on this machine, and a loop that makes them cannot be vectorized. The functions here are
the same polynomials as the C libraries', inlined: range reduction by a two- or three-part constant (Cody and
Waite), then a minimax or Taylor polynomial, the quadrant or the power of two chosen without a branch. Each is
held to the library function by tests/test_vecmath.py (sin / cos within 2 ulp of 1 on [-4π, 4π]; exp within
1e-14 relative), so a caller's result changes by round-off only.

Callers must compile with fast-math flags that exclude ``reassoc`` (the rounding trick of :func:`sincos`
adds and subtracts 1.5 · 2^52, which reassociation would fold away); :data:`FLAGS` are such flags.
"""

from __future__ import annotations

import numba as nb
import numpy as np

__all__ = ["FLAGS", "sincos", "exp_split", "exp_join"]

#: LLVM fast-math flags under which these functions are exact to their stated error: no NaN or inf inputs, no
#: signed zeros, fused multiply-adds, but no reassociation.
FLAGS = {"nnan", "ninf", "nsz", "arcp", "contract", "afn"}

_TWO_OVER_PI = 0.6366197723675814
# π/2 in three parts (Cephes' DP1..DP3 for π/4, doubled): q · _PIO2_1 is exact for |q| < 2^24
_PIO2_1 = 1.570796251296997
_PIO2_2 = 7.549789415861596e-08
_PIO2_3 = 5.390302858158119e-15
_SHIFT = 6755399441055744.0  # 1.5 * 2**52: x + _SHIFT - _SHIFT rounds x to the nearest integer
# Cephes sin.c: sin r = r + r^3 P(r^2), cos r = 1 - r^2 / 2 + r^4 Q(r^2) on |r| <= π/4
_S = (1.58962301576546568060e-10, -2.50507477628578072866e-8, 2.75573136213857245213e-6,
      -1.98412698295895385996e-4, 8.33333333332211858878e-3, -1.66666666666666307295e-1)
_C = (-1.13585365213876817300e-11, 2.08757008419747316778e-9, -2.75573141792967388112e-7,
      2.48015872888517045348e-5, -1.38888888888730564116e-3, 4.16666666666665929218e-2)


@nb.njit(cache=True, fastmath=FLAGS, inline="always")
def sincos(x):
    """(sin x, cos x) of a finite float64 |x| < 2^24 (rad), branch-free: within 2 ulp of 1 of math.sin / cos."""
    q = (x * _TWO_OVER_PI + _SHIFT) - _SHIFT  # the nearest multiple of π/2
    r = ((x - q * _PIO2_1) - q * _PIO2_2) - q * _PIO2_3  # |r| <= π/4
    z = r * r
    ps = ((((_S[0] * z + _S[1]) * z + _S[2]) * z + _S[3]) * z + _S[4]) * z + _S[5]
    pc = ((((_C[0] * z + _C[1]) * z + _C[2]) * z + _C[3]) * z + _C[4]) * z + _C[5]
    s = r + r * z * ps
    c = 1.0 - 0.5 * z + z * z * pc
    n = nb.int64(q) & 3
    swap = (n & 1) == 1
    sn = c if swap else s
    cs = s if swap else c
    sn = -sn if (n & 2) == 2 else sn
    cs = -cs if ((n + 1) & 2) == 2 else cs
    return sn, cs


# exp(t) for -708 <= t <= 0: t = k ln 2 + r (k rounded by adding and subtracting 1.5 * 2**52), exp(r) by its
# Taylor polynomial to r**11 on |r| <= ln 2 / 2 (relative error under 1e-14), 2**k by writing k into the
# exponent bits. Two steps, because numba has no scalar bit cast: :func:`exp_split` per element into two
# float arrays, then :func:`exp_join` over the arrays (a bit view of one of them).
_LOG2E = 1.4426950408889634
_LN2_HI = 6.93147180369123816490e-01
_LN2_LO = 1.90821492927058770002e-10
_SHIFT_BITS = 4843621399236968448  # the IEEE-754 bits of _SHIFT


@nb.njit(cache=True, fastmath=FLAGS, inline="always")
def exp_split(t):
    """exp(t) for finite -708 <= t <= 0 as two floats (a, p): exp(t) = p · 2^k with k held in the low bits of
    ``a``. Store both (a in a float64 array ``a``, p in ``p``), then :func:`exp_join` makes ``a[j] = exp(t_j)``."""
    s = t * _LOG2E + _SHIFT
    kk = s - _SHIFT
    r = t - kk * _LN2_HI - kk * _LN2_LO
    q = 1.0 / 39916800.0
    q = q * r + 1.0 / 3628800.0
    q = q * r + 1.0 / 362880.0
    q = q * r + 1.0 / 40320.0
    q = q * r + 1.0 / 5040.0
    q = q * r + 1.0 / 720.0
    q = q * r + 1.0 / 120.0
    q = q * r + 1.0 / 24.0
    q = q * r + 1.0 / 6.0
    q = q * r + 0.5
    q = q * r + 1.0
    q = q * r + 1.0
    return s, q


@nb.njit(cache=True, fastmath=FLAGS, inline="always")
def exp_join(a, p, n):
    """``a[j] = p[j] · 2^k_j`` for j < n: the exp values from :func:`exp_split`'s parts, in place (a caller with a
    chunk passes its slices: the loops run from 0, so numba needs no wrap-around check and they vectorize)."""
    bits = a.view(np.int64)
    for j in range(n):
        bits[j] = (bits[j] - _SHIFT_BITS + 1023) << 52  # 2**k
    for j in range(n):
        a[j] = a[j] * p[j]
