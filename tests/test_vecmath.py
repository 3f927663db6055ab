"""hybridloc.vecmath: the written-out sin / cos / exp held to the C library's, element by element."""

import math

import numba as nb
import numpy as np

from hybridloc.vecmath import FLAGS, exp_join, exp_split, sincos


@nb.njit(fastmath=FLAGS)
def _sincos_all(x, s, c):
    for i in range(x.shape[0]):
        s[i], c[i] = sincos(x[i])


@nb.njit(fastmath=FLAGS)
def _exp_all(t, a, p):
    for i in range(t.shape[0]):
        a[i], p[i] = exp_split(t[i])
    exp_join(a, p, t.shape[0])


def test_sincos_within_one_ulp_of_one_on_four_turns_and_at_the_quadrant_edges():
    rng = np.random.default_rng(0)
    edges = np.array([k * math.pi / 4 + d for k in range(-16, 17) for d in (-1e-12, 0.0, 1e-12)])
    x = np.concatenate([rng.uniform(-4 * math.pi, 4 * math.pi, 200_000), edges, [0.0, math.pi, -math.pi, 1e-300]])
    s, c = np.empty_like(x), np.empty_like(x)
    _sincos_all(x, s, c)
    ulp1 = np.spacing(1.0)  # 2.2e-16
    assert np.abs(s - np.sin(x)).max() <= ulp1 and np.abs(c - np.cos(x)).max() <= ulp1
    assert s[-4] == 0.0 and c[-4] == 1.0 and abs(s[-3]) < 1e-15 and c[-3] == -1.0  # sin 0, cos π
    # every quadrant's signs: sin and cos of 30°, 120°, 210°, 300°
    q = np.radians([30.0, 120.0, 210.0, 300.0])
    s4, c4 = np.empty(4), np.empty(4)
    _sincos_all(q, s4, c4)
    np.testing.assert_allclose(s4, [0.5, math.sqrt(3) / 2, -0.5, -math.sqrt(3) / 2], rtol=1e-15)
    np.testing.assert_allclose(c4, [math.sqrt(3) / 2, -0.5, -math.sqrt(3) / 2, 0.5], rtol=1e-15)


def test_exp_relative_error_under_1e_14_on_its_domain():
    t = np.concatenate([np.linspace(-708.0, 0.0, 100_001), [-0.5 * math.log(2), -math.log(2), 0.0, -1e-300]])
    a, p = np.empty_like(t), np.empty_like(t)
    _exp_all(t, a, p)
    want = np.exp(t)
    assert np.max(np.abs(a / want - 1.0)) < 1e-14
    assert a[-2] == 1.0 and a[-1] == 1.0 and a[-3] == 0.5
