"""The network output as a measurement: covariance units and floors, the heavy-tailed likelihood."""

import math

import numpy as np
import pytest
from hybridhelp import pred

from hybridloc.hybrid.measurement import gauss_logpdf, heavy_tailed_loglik, is_finite_prediction, prediction_covariance


def test_prediction_covariance_units_and_floors():
    c = prediction_covariance(pred([0, 0, 0], u_p=0.08, u_q=0.01))
    np.testing.assert_allclose(np.diag(c), [0.04, 0.04, 0.01])  # u_p is x + y variance
    c = prediction_covariance(pred([0, 0, 0], u_p=0.08, u_q=0.01), inflation=2.0, pos_floor_m=0.5)
    np.testing.assert_allclose(np.diag(c), [0.25, 0.25, 0.04])
    c = prediction_covariance(pred([0, 0, 0], u_p=0.0, u_q=50.0), yaw_floor_rad=0.1)
    np.testing.assert_allclose(np.diag(c), [1e-6, 1e-6, math.pi**2])  # std floor 1 mm, heading capped at pi


def test_heavy_tailed_network_likelihood_hand_value():
    cov = np.diag([0.1, 0.1, 0.05])
    x = np.array([[1.0, 1.0, 0.0], [1.3, 1.0, 0.1], [9.0, 4.0, 3.0]])
    mean = np.array([1.0, 1.0, 0.0])
    log_u = -math.log(30.0 * 2 * math.pi)  # 30 m² of free space
    got = heavy_tailed_loglik(x.copy(), mean, cov, 0.2, log_u)
    d = x - mean
    gauss = np.exp(-0.5 * np.sum(d**2 / np.diag(cov), axis=1)) / np.sqrt((2 * np.pi) ** 3 * np.prod(np.diag(cov)))
    np.testing.assert_allclose(got, np.log(0.8 * gauss + 0.2 / (30.0 * 2 * np.pi)), rtol=1e-9)
    assert got[2] == pytest.approx(np.log(0.2 / (30.0 * 2 * np.pi)), rel=1e-6)  # bounded by the uniform floor
    np.testing.assert_allclose(heavy_tailed_loglik(x.copy(), mean, cov, 0.0, log_u), gauss_logpdf(x, mean, cov),
                               rtol=1e-13)
    # the floor fused in the kernel is NumPy's logaddexp, across the range where either side dominates
    far = np.column_stack([np.linspace(1.0, 4.0, 301), np.ones(301), np.zeros(301)])
    np.testing.assert_allclose(heavy_tailed_loglik(far, mean, cov, 0.2, log_u),
                               np.logaddexp(math.log(0.8) + gauss_logpdf(far, mean, cov), math.log(0.2) + log_u),
                               rtol=1e-13)


def test_gauss_logpdf_wraps_the_heading():
    cov = np.diag([1.0, 1.0, 0.01])
    a = gauss_logpdf(np.array([[0.0, 0.0, math.pi - 0.05]]), np.array([0.0, 0.0, -math.pi + 0.05]), cov)
    b = gauss_logpdf(np.array([[0.0, 0.0, 0.05]]), np.array([0.0, 0.0, -0.05]), cov)
    assert a[0] == pytest.approx(b[0], rel=1e-9)  # 0.1 rad apart across the seam, as near zero


def test_finite_prediction_check():
    assert is_finite_prediction(pred([1, 2, 0]))
    assert not is_finite_prediction(pred([np.nan, 2, 0]))
    assert not is_finite_prediction(pred([1, 2, 0], u_p=np.inf))


def test_mixture_kernel_equals_the_numpy_reference():
    """Several modes go through the one-pass kernel: equal to the per-mode NumPy sum (rtol 1e-12), headings
    across the ±π seam and headings off [-π, π] included; zero-weight modes drop out; one mode is
    gauss_logpdf."""
    from hybridloc.hybrid.measurement import mixture_logpdf, mixture_logpdf_reference

    rng = np.random.default_rng(4)
    x = np.column_stack([rng.uniform(0, 8, 500), rng.uniform(0, 6, 500), rng.uniform(-math.pi, math.pi, 500)])
    x[:3] = [[1.0, 1.0, math.pi - 0.01], [1.0, 1.0, -math.pi + 0.01], [50.0, -40.0, 0.0]]  # seam, far away
    comps = []
    for k, w in enumerate([0.5, 0.3, 0.2, 0.0]):
        a = rng.normal(size=(3, 3)) * 0.3
        comps.append((np.array([1.0 + 2 * k, 1.0 + k, math.pi - 0.02 * k]), a @ a.T + np.diag([0.05, 0.05, 0.02]), w))
    got = mixture_logpdf(x, comps)
    np.testing.assert_allclose(got, mixture_logpdf_reference(x, comps), rtol=1e-12)
    np.testing.assert_allclose(got, mixture_logpdf_reference(x, comps[:3]), rtol=1e-12)  # w = 0 adds nothing
    w = np.array([c[2] for c in comps[:3]])
    dens = sum(wk * np.exp(gauss_logpdf(x, m, c)) for (m, c, _), wk in zip(comps[:3], w))
    np.testing.assert_allclose(got[:2], np.log(dens[:2]), rtol=1e-12)  # the seam by hand
    one = [(comps[0][0], comps[0][1], 1.0)]
    np.testing.assert_allclose(mixture_logpdf(x, one), gauss_logpdf(x, comps[0][0], comps[0][1]), rtol=1e-13)
    off = x.copy()
    off[:, 2] += rng.choice([-4, -2, 2, 4], size=len(x)) * math.pi  # the same headings, off the principal range
    np.testing.assert_allclose(mixture_logpdf(off, comps), got, rtol=1e-11)
