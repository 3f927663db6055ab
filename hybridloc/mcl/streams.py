"""Counter-based random streams for the particle kernels: every particle draws from its own stream, so a
numba kernel can draw inside its loop, on one thread or two, with the same result.

A kernel call gets one 64-bit ``key`` drawn from the caller's generator (:func:`new_key`: the only draw
from it), so the same seed gives the same particles. Particle i's stream is SplitMix64 (Steele, Lea &
Flood 2014; the generator Java's SplittableRandom and NumPy's SeedSequence mixing build on) started at
``mix64(key + (i + 1) · γ)``; each draw advances the state by γ and outputs its 64-bit mix. Normals come
from the 256-layer ziggurat of Marsaglia & Tsang (2000) with NumPy's tables and 52-bit mantissas (the
algorithm of NumPy's ``random_standard_normal``), uniforms in [0, 1) from the top 53 bits.

:func:`draws` returns what a kernel draws, for the NumPy references and the tests
(tests/mcl/test_mcl_streams.py: moments, tails, Kolmogorov–Smirnov, no correlation between particles).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

__all__ = ["ZIGGURAT", "new_key", "stream_start", "next_uniform", "next_normal", "draws"]

_GAMMA = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_ZIG_R = 3.6541528853610088  # the right edge of the base layer of the 256-layer ziggurat
_ZIG_V = 0.00492867323399  # the area of each layer


def _ziggurat_tables() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """ki (256,) uint64, wi (256,), fi (256,) of the 256-layer ziggurat for 52-bit magnitudes."""
    m1 = 2.0**52
    ki, wi, fi = np.zeros(256, dtype=np.uint64), np.zeros(256), np.zeros(256)
    dn = tn = _ZIG_R
    q = _ZIG_V / math.exp(-0.5 * dn * dn)
    ki[0] = np.uint64((dn / q) * m1)
    wi[0], wi[255] = q / m1, dn / m1
    fi[0], fi[255] = 1.0, math.exp(-0.5 * dn * dn)
    for i in range(254, 0, -1):
        dn = math.sqrt(-2.0 * math.log(_ZIG_V / dn + math.exp(-0.5 * dn * dn)))
        ki[i + 1] = np.uint64((dn / tn) * m1)
        tn = dn
        fi[i], wi[i] = math.exp(-0.5 * dn * dn), dn / m1
    return ki, wi, fi


#: (ki, wi, fi): the ziggurat's tables, passed to the kernels as arguments
ZIGGURAT = _ziggurat_tables()


def new_key(rng: np.random.Generator) -> np.uint64:
    """One 64-bit key from the caller's generator (its only draw for a kernel call)."""
    return rng.integers(0, np.iinfo(np.uint64).max, dtype=np.uint64, endpoint=True)


@nb.njit(cache=True, inline="always")
def _mix64(z):
    z = (z ^ (z >> np.uint64(30))) * _M1
    z = (z ^ (z >> np.uint64(27))) * _M2
    return z ^ (z >> np.uint64(31))


@nb.njit(cache=True, inline="always")
def stream_start(key, i):
    """The state of particle i's stream under ``key`` (uint64)."""
    return _mix64(key + (np.uint64(i) + np.uint64(1)) * _GAMMA)


@nb.njit(cache=True, inline="always")
def _next(s):
    s = s + _GAMMA
    return s, _mix64(s)


@nb.njit(cache=True, inline="always")
def _unit(r):
    return float(r >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@nb.njit(cache=True, inline="always")
def next_uniform(s):
    """(new state, a uniform in [0, 1))."""
    s, r = _next(s)
    return s, _unit(r)


@nb.njit(cache=True, inline="always")
def next_normal(s, ki, wi, fi):
    """(new state, a standard normal): the ziggurat, its base-strip tail by Marsaglia's exponential method."""
    while True:
        s, r = _next(s)
        idx = r & np.uint64(0xFF)
        r = r >> np.uint64(8)
        rabs = (r >> np.uint64(1)) & np.uint64(0x000FFFFFFFFFFFFF)
        # the sign as a factor, not a branch: a coin flip mispredicts half the time (3.4 -> 1.3 ms for 100k
        # particles' three normals and a uniform; x * -1.0 is -x exactly, the same draws)
        x = float(rabs) * wi[idx] * (1.0 - 2.0 * float(r & np.uint64(1)))
        if rabs < ki[idx]:
            return s, x  # inside the layer's rectangle: 99.3 % of the draws
        if idx == 0:
            while True:
                s, a = _next(s)
                s, b = _next(s)
                xx = -math.log1p(-_unit(a)) / _ZIG_R
                yy = -math.log1p(-_unit(b))
                if yy + yy > xx * xx:
                    return s, (-(_ZIG_R + xx) if (rabs >> np.uint64(8)) & np.uint64(1) else _ZIG_R + xx)
        else:
            s, a = _next(s)
            if (fi[idx - 1] - fi[idx]) * _unit(a) + fi[idx] < math.exp(-0.5 * x * x):
                return s, x


@nb.njit(cache=True)
def _draws(key, n, k, uniforms, ki, wi, fi):
    z = np.empty((k, n))
    u = np.empty((uniforms, n))
    for i in range(n):
        s = stream_start(key, i)
        for j in range(k):
            s, z[j, i] = next_normal(s, ki, wi, fi)
        for j in range(uniforms):
            s, u[j, i] = next_uniform(s)
    return z, u


def draws(key, n: int, normals: int = 3, uniforms: int = 1):
    """What a kernel that draws ``normals`` normals then ``uniforms`` uniforms per particle draws under ``key`` for
    n particles: z (normals, n) standard normals and u (n,) uniforms in [0, 1) (``uniforms`` > 1: (uniforms, n))."""
    z, u = _draws(np.uint64(key), int(n), int(normals), int(uniforms), *ZIGGURAT)
    return z, (u[0] if uniforms == 1 else u)
