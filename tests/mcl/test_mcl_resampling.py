"""Resamplers against filterpy (same uniforms), the PR #186 round-off guard, adversarial weights."""

import math

import filterpy.monte_carlo.resampling as fp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.special import logsumexp

from hybridloc.errors import InputError
from hybridloc.mcl import effective_sample_size, normalize_log_weights, resample
from hybridloc.mcl.resampling import (
    _residual_copies,
    multinomial_from_uniforms,
    residual_from_uniforms,
    stratified_from_uniforms,
    systematic_from_uniforms,
    systematic_resample,
)


def _drive_filterpy(monkeypatch, u):
    """filterpy draws from numpy.random.random; hand it our uniforms instead (no global seeding)."""
    u = np.asarray(u, dtype=np.float64)
    monkeypatch.setattr(fp, "random", lambda *size: u.reshape(-1)[: size[0]].copy() if size else float(u))


def _weights(seed, n):
    w = np.random.default_rng(seed).random(n) ** 3
    return w / w.sum()


@pytest.mark.parametrize("seed", range(5))
def test_systematic_equals_filterpy_with_same_uniform(seed, monkeypatch):
    w = _weights(seed, 500)
    u0 = np.random.default_rng(seed).random()
    _drive_filterpy(monkeypatch, u0)
    ref = fp.systematic_resample(w)
    np.testing.assert_array_equal(systematic_from_uniforms(w, u0), ref)


@pytest.mark.parametrize("seed", range(5))
def test_stratified_equals_filterpy_with_same_uniforms(seed, monkeypatch):
    w = _weights(seed, 400)
    u = np.random.default_rng(seed).random(400)
    _drive_filterpy(monkeypatch, u)
    ref = fp.stratified_resample(w)
    np.testing.assert_array_equal(stratified_from_uniforms(w, u), ref)


@pytest.mark.parametrize("seed", range(5))
def test_multinomial_equals_filterpy_with_same_uniforms(seed, monkeypatch):
    w = _weights(seed, 300)
    u = np.random.default_rng(seed).random(300)
    _drive_filterpy(monkeypatch, u)
    ref = fp.multinomial_resample(w)
    np.testing.assert_array_equal(multinomial_from_uniforms(w, u), ref)


def test_residual_deterministic_part_equals_filterpy_and_counts_are_unbiased(monkeypatch):
    w = _weights(3, 200)
    _drive_filterpy(monkeypatch, np.random.default_rng(0).random(200))
    ref = fp.residual_resample(w)
    copies, _, _ = _residual_copies(w)
    k = int(copies.sum())
    ours = residual_from_uniforms(w, np.random.default_rng(0).random(200))
    np.testing.assert_array_equal(ours[:k], ref[:k])  # floor(N w) copies, in order
    # the residual draw: E[count_i] = N w_i (filterpy's residual w - copies is biased, see module doc)
    rng = np.random.default_rng(1)
    counts = np.zeros(200)
    reps = 2000
    for _ in range(reps):
        counts += np.bincount(residual_from_uniforms(w, rng.random(200)), minlength=200)
    np.testing.assert_allclose(counts / reps, 200 * w, atol=0.08)


def test_round_off_guard_pr186(monkeypatch):
    # ten weights of 0.1: the cumulative sum ends at 0.9999999999999999 < 1
    w = np.full(10, 0.1)
    assert np.cumsum(w)[-1] < 1.0
    u0 = 1.0 - 2**-53  # the largest uniform below 1
    _drive_filterpy(monkeypatch, u0)  # the same uniform makes filterpy run off the end
    with pytest.raises(IndexError):
        fp.systematic_resample(w)
    idx = systematic_from_uniforms(w, u0)
    assert idx.shape == (10,) and idx[-1] == 9 and np.all(np.diff(idx) >= 0)
    assert np.bincount(idx, minlength=10).max() <= 2  # ties at the float boundaries move one index at most


finite_w = st.floats(min_value=0.0, max_value=1e300, allow_nan=False, allow_infinity=False)
weird_w = st.sampled_from([0.0, 5e-324, 1e-310, 1e-300, 1e-16, 1.0, 1e300, 1.7976931348623157e308])


@settings(max_examples=300, deadline=None)
@given(w=st.lists(st.one_of(finite_w, weird_w), min_size=1, max_size=60),
       u=st.floats(min_value=0.0, max_value=1.0 - 2**-53),
       method=st.sampled_from(["systematic", "stratified", "residual", "multinomial"]),
       n_out=st.one_of(st.none(), st.integers(1, 120)))
def test_indices_always_in_range_and_never_pick_zero_weight(w, u, method, n_out):
    w = np.asarray(w)
    m = len(w) if n_out is None else n_out
    if method == "systematic":
        idx = systematic_from_uniforms(w, u, n_out)
    elif method == "stratified":
        idx = stratified_from_uniforms(w, np.full(m, u))
    elif method == "multinomial":
        idx = multinomial_from_uniforms(w, np.full(m, u))
    else:
        idx = residual_from_uniforms(w, np.full(m, u), n_out)
    assert idx.shape == (m,) and idx.dtype == np.int64
    assert np.all((idx >= 0) & (idx < len(w)))
    if np.any(w > 0):
        assert np.all(w[idx] > 0)


@settings(max_examples=200, deadline=None)
@given(lw=st.lists(st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                             st.sampled_from([-np.inf, -1e308, 700.0, -745.0])), min_size=1, max_size=50),
       seed=st.integers(0, 2**32 - 1))
def test_resample_from_any_log_weights(lw, seed):
    lw = np.asarray(lw)
    idx = resample(lw, np.random.default_rng(seed), "systematic")
    assert idx.shape == lw.shape and np.all((idx >= 0) & (idx < lw.shape[0]))
    norm, _ = normalize_log_weights(lw)
    assert not np.any(np.isnan(norm))


def test_same_seed_same_indices():
    w = _weights(0, 1000)
    a = systematic_resample(w, np.random.default_rng(5))
    b = systematic_resample(w, np.random.default_rng(5))
    c = systematic_resample(w, np.random.default_rng(6))
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)


def test_normalize_and_ess():
    lw = np.array([-1000.0, -1001.0, -1002.5, -np.inf])
    norm, total = normalize_log_weights(lw)
    assert total == pytest.approx(logsumexp(lw))
    assert logsumexp(norm) == pytest.approx(0.0, abs=1e-12)
    assert effective_sample_size(np.zeros(8)) == pytest.approx(8.0)
    assert effective_sample_size(np.array([0.0, -np.inf, -np.inf])) == pytest.approx(1.0)
    # two equal weights out of three particles: ESS 2
    assert effective_sample_size(np.array([math.log(0.5), math.log(0.5), -np.inf])) == pytest.approx(2.0)
    norm, total = normalize_log_weights(np.full(4, -np.inf))
    assert total == -np.inf and np.allclose(norm, -math.log(4))


def test_bad_weights_raise_input_error():
    with pytest.raises(InputError):
        systematic_from_uniforms(np.array([0.5, -0.1]), 0.3)
    with pytest.raises(InputError):
        systematic_from_uniforms(np.array([]), 0.3)
    with pytest.raises(InputError):
        resample(np.zeros(3), np.random.default_rng(0), "bogus")


def _index_path(poses, w, rng, m, p_inject, sample_free):
    """resample_set's systematic step through the index functions: the reference of systematic_gather."""
    from hybridloc.mcl.resampling import systematic_resample

    out = poses[systematic_resample(w, rng, m)]
    injected = int(rng.binomial(m, p_inject)) if p_inject > 0 else 0
    if injected:
        out[rng.choice(m, size=injected, replace=False)] = sample_free(injected)
    return out, injected


def _free_sampler(seed):
    r = np.random.default_rng(seed)
    return lambda k: r.normal(size=(k, 3))


def test_fused_systematic_gather_gives_the_same_particles_bit_for_bit():
    """resample_set (systematic_gather, with and without a buffer) against the index path, same seeds: skewed,
    uniform, all-zero (uniform fallback) and one-hot weights, N -> N and N -> M; injection on top draws alike."""
    from hybridloc.mcl.resampling import resample_set

    rng = np.random.default_rng(9)
    for t in range(30):
        n = int(rng.integers(1, 4000))
        m = n if t % 2 else int(rng.integers(1, 4000))
        poses = rng.normal(size=(n, 3))
        w = [rng.random(n) ** 6, np.ones(n), np.zeros(n), np.eye(1, n, int(rng.integers(0, n)))[0]][t % 4]
        p_inj = 0.1 * (t % 3)
        a, ia = _index_path(poses, w, np.random.default_rng(t), m, p_inj, _free_sampler(t))
        buf = np.empty((m, 3))
        b, ib = resample_set(poses, w, np.random.default_rng(t), "systematic", m, None, p_inj, _free_sampler(t),
                             out=buf)
        c, ic = resample_set(poses, w, np.random.default_rng(t), "systematic", m, None, p_inj, _free_sampler(t))
        assert b is buf and ia == ib == ic
        np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(a, c)


def test_systematic_gather_counts_on_the_edges_equal_the_merge():
    """Where c_j m - u0 is an integer (equal or dyadic weights, u0 = 0 or 1/2) the counted merge checks the
    positions themselves: the same indices as systematic_from_uniforms, for u0 up to the largest below 1."""
    from hybridloc.mcl.resampling import systematic_from_uniforms, systematic_gather

    rng = np.random.default_rng(21)
    for t in range(400):
        n = int(rng.integers(1, 300))
        m = [n, 2 * n, max(1, n // 3), int(rng.integers(1, 700))][t % 4]
        w = [np.ones(n), rng.integers(0, 4, n).astype(float), rng.random(n) ** 5, 2.0 ** -rng.integers(0, 6, n)][t % 4]
        if w.sum() == 0:
            w[0] = 1.0
        u0 = [0.0, 0.5, 1.0 - 2.0**-53, float(rng.random())][(t // 4) % 4]
        poses = np.column_stack([np.arange(n, dtype=float), rng.normal(size=n), rng.normal(size=n)])
        out = np.empty((m, 3))
        systematic_gather(w, u0, poses, out)
        np.testing.assert_array_equal(out, poses[systematic_from_uniforms(w, u0, m)])


@pytest.mark.parametrize("case", ["spread", "nan_inf", "all_minus_inf", "huge", "one"])
def test_fused_normalization_equals_the_numpy_rules(case):
    """normalize_weights (the filter step's one pass): normalize_log_weights, exp of it and the ESS, to round-off,
    with the same rules for NaN / +inf (as -inf) and an all -inf set (uniform, total -inf)."""
    from hybridloc.mcl.resampling import normalize_weights

    rng = np.random.default_rng(11)
    lw = {"spread": rng.normal(0.0, 30.0, 5000), "huge": rng.normal(0.0, 1.0, 300) - 1e300,
          "nan_inf": np.array([0.5, np.nan, np.inf, -np.inf, -2.0, 1.5]), "all_minus_inf": np.full(7, -np.inf),
          "one": np.array([-3.0])}[case]
    got_lw, total, w, ess = normalize_weights(lw)
    want_lw, want_total = normalize_log_weights(lw)
    finite = np.isfinite(want_lw)
    np.testing.assert_array_equal(np.isfinite(got_lw), finite)
    np.testing.assert_allclose(got_lw[finite], want_lw[finite], rtol=1e-12, atol=1e-12)
    assert total == pytest.approx(want_total, rel=1e-14) if np.isfinite(want_total) else total == want_total
    np.testing.assert_allclose(w, np.exp(want_lw), rtol=1e-12, atol=1e-300)
    assert w.sum() == pytest.approx(1.0, rel=1e-12)
    assert ess == pytest.approx(effective_sample_size(lw), rel=1e-12)
    if case == "nan_inf":
        assert w[1] == w[2] == w[3] == 0.0
    if case == "all_minus_inf":
        assert ess == 7.0 and np.all(w == 1.0 / 7)
    empty = normalize_weights(np.zeros(0))
    assert empty[0].shape == (0,) and empty[1] == -np.inf and empty[3] == 0.0


@pytest.mark.parametrize("case", ["spread", "nan_inf", "all_minus_inf", "tiny"])
def test_normalization_builds_are_bit_identical(case):
    """The serial and the parallel normalization (NORMALIZE_THREADS picks by timing) sum the same fixed chunks in
    the same order: the same log-weights, weights, total and ESS, bit for bit, at any size (fewer particles than
    chunks included)."""
    from hybridloc.mcl.weights import _normalize_kernel, _normalize_kernel_parallel

    rng = np.random.default_rng(5)
    lw = {"spread": rng.normal(0.0, 40.0, 100_003),
          "nan_inf": np.where(rng.random(50_001) < 0.1, np.nan, rng.normal(0, 5, 50_001)),
          "all_minus_inf": np.full(30_000, -np.inf), "tiny": np.array([-1.0, 2.0, -np.inf])}[case]
    if case == "nan_inf":
        lw[::97] = np.inf
    outs = []
    for fn in (_normalize_kernel, _normalize_kernel_parallel):
        a, b = np.empty_like(lw), np.empty_like(lw)
        total, ess = fn(lw, a, b)
        outs.append((a, b, total, ess))
    np.testing.assert_array_equal(outs[0][0], outs[1][0])
    np.testing.assert_array_equal(outs[0][1], outs[1][1])
    assert outs[0][2] == outs[1][2] and outs[0][3] == outs[1][3]
    assert np.all(np.isfinite(outs[0][1])) and outs[0][1].sum() == pytest.approx(1.0, rel=1e-12)
