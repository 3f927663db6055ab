"""The counter-based streams of the particle kernels (hybridloc.mcl.streams): standard normals and uniforms by
their moments, tails and Kolmogorov–Smirnov distance, the ziggurat's slow paths taken, no correlation within a
particle's draws or between neighbouring particles, and one key per call from the caller's generator."""

import math

import numpy as np
import pytest
from scipy import stats

from hybridloc.mcl.streams import ZIGGURAT, draws, new_key

N = 400_000


@pytest.fixture(scope="module")
def sample():
    return draws(np.uint64(2024), N)


def test_normals_are_standard_normal(sample):
    z, _ = sample
    x = z.ravel()  # 1.2 M normals
    se = 1.0 / math.sqrt(x.size)
    assert abs(x.mean()) < 5 * se and abs(x.var() - 1.0) < 5 * math.sqrt(2.0) * se
    assert abs(stats.skew(x)) < 5 * math.sqrt(6.0) * se and abs(stats.kurtosis(x)) < 5 * math.sqrt(24.0) * se
    assert stats.kstest(x[:200_000], "norm").pvalue > 1e-3
    for c in (2.0, 3.0, 3.6541528853610088, 4.0):  # the last two lie in the base strip's tail (its own sampler)
        p = 2 * stats.norm.sf(c)
        got = np.mean(np.abs(x) > c)
        assert abs(got - p) < 5 * math.sqrt(p / x.size), (c, got, p)


def test_uniforms_are_uniform_on_the_half_open_unit_interval(sample):
    _, u = sample
    assert u.min() >= 0.0 and u.max() < 1.0
    assert abs(u.mean() - 0.5) < 5 * math.sqrt(1 / 12 / N)
    assert stats.kstest(u, "uniform").pvalue > 1e-3


def test_no_correlation_within_or_between_particles(sample):
    z, u = sample
    bound = 5.0 / math.sqrt(N)
    for a, b in ((z[0], z[1]), (z[1], z[2]), (z[2], u), (z[0, 1:], z[0, :-1]), (u[1:], u[:-1])):
        assert abs(np.corrcoef(a, b)[0, 1]) < bound


def test_same_key_same_draws_and_the_prefix_does_not_depend_on_n():
    z1, u1 = draws(np.uint64(7), 1000)
    z2, u2 = draws(np.uint64(7), 50)
    np.testing.assert_array_equal(z1[:, :50], z2)  # particle i's stream depends on (key, i) only
    np.testing.assert_array_equal(u1[:50], u2)
    z3, _ = draws(np.uint64(8), 50)
    assert not np.any(z3 == z2)


def test_one_key_per_call_from_the_callers_generator():
    a, b = np.random.default_rng(3), np.random.default_rng(3)
    k = new_key(a)
    assert isinstance(k, np.uint64) and k == new_key(b)
    assert a.bit_generator.state == b.bit_generator.state
    assert new_key(a) != k


def test_ziggurat_layers_have_equal_area():
    """The defining property of the 256-layer ziggurat of the unnormalized density f(x) = exp(-x²/2): with x_i the
    layers' right edges (wi · 2^52) and f_i = f(x_i), every rectangle x_i (f_{i-1} - f_i) and the base strip
    r f(r) + the tail beyond r have the same area v."""
    ki, wi, fi = ZIGGURAT
    x = wi * 2.0**52
    v = 0.00492867323399
    np.testing.assert_allclose(fi[1:], np.exp(-0.5 * x[1:] ** 2), rtol=1e-12)
    np.testing.assert_allclose(x[1:] * (fi[:-1] - fi[1:]), v, rtol=1e-8)
    r = x[255]
    assert r * math.exp(-0.5 * r * r) + math.sqrt(2 * math.pi) * stats.norm.sf(r) == pytest.approx(v, rel=1e-9)
    assert ki.dtype == np.uint64 and np.all(np.diff(x[1:]) > 0)  # the edges widen toward the base strip (255)
