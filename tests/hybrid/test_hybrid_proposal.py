"""The mixture proposal: the KDE kernel against its NumPy reference, the proposal divided out, the policy."""

import math

import numpy as np
import pytest
from hybridhelp import LIDAR

from hybridloc.grid import load_map
from hybridloc.hybrid import InjectionParams, MixtureProposal, injection_fraction
from hybridloc.hybrid.proposal import log_kde_se2, log_kde_se2_reference
from hybridloc.mcl import Estimate, MCLParams, MonteCarloLocalizer


def test_kde_kernel_matches_numpy_reference(rng):
    x = np.column_stack([rng.normal(size=(50, 2)), rng.uniform(-np.pi, np.pi, 50)])
    ref = np.column_stack([rng.normal(size=(30, 2)), rng.uniform(-np.pi, np.pi, 30)])
    ref[0, 2], x[0, 2] = np.pi - 0.01, -np.pi + 0.01  # across the ±pi seam
    lw = np.log(rng.dirichlet(np.ones(30)))
    h = np.array([0.3, 0.3, 0.2])
    np.testing.assert_allclose(log_kde_se2(x, ref, lw, h), log_kde_se2_reference(x, ref, lw, h), rtol=1e-10)
    # the parallel kernel (used for large particle sets) gives bit-identical values, far-away poses included
    far = np.vstack([x, [[1e3, 1e3, 0.0]]])
    serial = log_kde_se2(far, ref, lw, h, parallel=False)
    np.testing.assert_array_equal(log_kde_se2(far, ref, lw, h, parallel=True), serial)
    assert np.isfinite(serial).all() and serial[-1] < -1e6
    assert log_kde_se2(np.zeros((0, 3)), ref, lw, h).shape == (0,)


def test_kde_kernel_edges(rng):
    """Kernels far below the row's maximum, weight-0 kernels, non-finite poses, headings at ±π."""
    h = np.array([0.3, 0.3, 0.2])
    ref = np.array([[0.0, 0.0, np.pi], [40.0, 0.0, 0.0], [1.0, 0.0, -np.pi], [0.5, 0.5, 0.0]])
    lw = np.array([math.log(0.5), math.log(0.3), math.log(0.2), -np.inf])  # the last kernel has weight 0
    x = np.array([[0.0, 0.0, -np.pi], [0.2, 0.1, 3.0], [40.0, 0.0, 0.0], [20.0, 0.0, 0.0], [1e4, 0.0, 0.0]])
    got = log_kde_se2(x, ref, lw, h)
    np.testing.assert_allclose(got, log_kde_se2_reference(x, ref, lw, h), rtol=1e-13)
    # hand-computed: at pose 0 the first kernel (heading difference 0 across the seam) and the third (1 m off,
    # heading difference 0) count; the 40 m one is exp(-8889) of them
    norm = -np.log(h).sum() - 1.5 * math.log(2 * math.pi)
    assert got[0] == pytest.approx(math.log(0.5 + 0.2 * math.exp(-0.5 / 0.09)) + norm, rel=1e-13)
    # a pose that is not finite gives NaN, the others their values; no finite kernel: -inf everywhere
    bad = np.vstack([x, [[np.nan, 0.0, 0.0], [np.inf, 0.0, 0.0]]])
    out = log_kde_se2(bad, ref, lw, h)
    np.testing.assert_array_equal(out[:5], got)
    assert np.isnan(out[5:]).all()
    assert (log_kde_se2(x, ref, np.full(4, -np.inf), h) == -np.inf).all()
    # the written-out exp over its whole range: two equal kernels, the second d bandwidths away along x, give
    # log(0.5 + 0.5 exp(-d²/2)) + norm; d²/2 up to 684 nats below the first kernel
    ref2 = np.zeros((2, 3))
    for di in np.linspace(0.0, 37.0, 41):
        ref2[1, 0] = di * h[0]
        v = log_kde_se2(np.zeros((1, 3)), ref2, np.log([0.5, 0.5]), h)[0]
        assert v == pytest.approx(math.log(0.5 + 0.5 * math.exp(-0.5 * di * di)) + norm, rel=1e-14, abs=1e-14)


def test_mixture_proposal_divides_out_the_proposal(lab_map_path):
    """Injected particles must not drag the weighted cloud toward the network pose by themselves:
    with no measurement the weighted mean after injection stays at the prior's mean."""
    grid = load_map(lab_map_path)
    prior_mean = np.array([2.0, 3.0, 0.0])
    net_mean = np.array([2.4, 3.0, 0.0])
    cov = np.diag([0.2**2, 0.2**2, 0.05**2])
    params = InjectionParams(kidnap_prior=1e-6, kde_bandwidth_m=0.1, kde_bandwidth_rad=0.05)
    log_u = -math.log(float(grid.free_mask.sum()) * grid.resolution**2 * 2 * math.pi)
    shifts_corrected, shifts_naive = [], []
    for seed in range(5):
        rng = np.random.default_rng(seed)
        mcl = MonteCarloLocalizer(grid, MCLParams(n_particles=4000), rng, lidar=LIDAR)
        mcl.init_gaussian(prior_mean, cov)
        before = mcl.poses.copy()
        MixtureProposal(params, grid, log_u, rng).apply(mcl, [(net_mean, cov, 1.0)], 0.5)
        w = np.exp(mcl.log_weights)
        shifts_corrected.append(np.sum(w * mcl.poses[:, 0]) / w.sum() - prior_mean[0])
        shifts_naive.append(mcl.poses[:, 0].mean() - before[:, 0].mean())  # equal weights, as als_ros
    assert abs(np.mean(shifts_corrected)) < 0.03
    assert np.mean(shifts_naive) > 0.15


def test_injection_policy():
    p = InjectionParams(fraction=0.05, rejected_fraction=0.02, agree_dist_m=1.0)
    cov = np.diag([0.5, 0.5, 0.1])
    est = Estimate(np.array([0.0, 0.0, 0.0]), np.diag([0.01, 0.01, 0.01]), "tracking", 100, 100.0, 0.0)
    near, far = np.array([0.3, 0.0, 0.0]), np.array([1.5, 0.0, 0.0])  # Mahalanobis 0.42 and 2.1: both agree
    assert injection_fraction(p, True, True, [(near, cov, 1.0)], est, 4.0) == 0.0  # particles already there
    assert injection_fraction(p, True, True, [(far, cov, 1.0)], est, 4.0) == 0.05  # agrees, but 1.5 m away
    assert injection_fraction(p, False, False, [(near, cov, 1.0)], est, 4.0) == 0.02  # not tracking: rejected fraction
    assert injection_fraction(p, True, True, [(near, cov, 1.0)], None, 4.0) == 0.05  # no estimate yet
    assert injection_fraction(p, True, True, [(np.array([4.0, 0, 0]), cov, 1.0)], est, 4.0) == 0.05  # disagrees


def test_injection_policy_with_several_modes():
    """A mixture output is skipped only when every accepted mode agrees with the estimate."""
    p = InjectionParams(fraction=0.05, agree_dist_m=1.0)
    cov = np.diag([0.5, 0.5, 0.1])
    est = Estimate(np.array([0.0, 0.0, 0.0]), np.diag([0.01, 0.01, 0.01]), "tracking", 100, 100.0, 0.0)
    near, other = np.array([0.3, 0.0, 0.0]), np.array([0.0, 4.0, 0.0])
    assert injection_fraction(p, True, True, [(near, cov, 0.7), (near * 0.5, cov, 0.3)], est, 4.0) == 0.0
    assert injection_fraction(p, True, True, [(near, cov, 0.7), (other, cov, 0.3)], est, 4.0) == 0.05


def test_mixture_draws_follow_the_weights(lab_map_path):
    grid = load_map(lab_map_path)
    prop = MixtureProposal(InjectionParams(), grid, -5.0, np.random.default_rng(4))
    a, b = np.array([1.0, 1.0, 0.0]), np.array([4.0, 3.0, 1.0])
    cov = np.diag([0.01, 0.01, 0.001])
    x = prop.draw([(a, cov, 0.75), (b, cov, 0.25)], 4000)
    near_b = np.hypot(*(x[:, :2] - b[:2]).T) < 0.5
    assert near_b.mean() == pytest.approx(0.25, abs=0.03) and np.all(np.hypot(*(x[~near_b, :2] - a[:2]).T) < 0.7)
