"""Odometry drift: the noisy increments have exactly the variances the alphas prescribe."""

from __future__ import annotations

import numpy as np
import pytest

from hybridloc.errors import ConfigError
from hybridloc.geometry import compose
from hybridloc.sim.odometry import OdometryParams, decompose, recompose, simulate_odometry


def _increments(odom, params):
    return decompose(odom[:-1], odom[1:], params.min_trans_m)


def test_straight_motion_variances():
    p = OdometryParams(alpha1_rad2_per_rad2=0.05, alpha2_rad2_per_m2=0.02, alpha3_m2_per_m2=0.04,
                       alpha4_m2_per_rad2=0.01)
    n, d = 40000, 0.1
    gt = np.zeros((n + 1, 3))
    gt[:, 0] = np.arange(n + 1) * d
    odom = simulate_odometry(gt, p, np.random.default_rng(0))
    inc = _increments(odom, p)
    # δrot1 ~ N(0, alpha2 d²), δtrans ~ N(d, alpha3 d²), δrot2 ~ N(0, alpha2 d²)
    assert inc[:, 0].var() == pytest.approx(0.02 * d**2, rel=0.04)
    assert inc[:, 1].mean() == pytest.approx(d, abs=4 * np.sqrt(0.04 / n) * d)
    assert inc[:, 1].var() == pytest.approx(0.04 * d**2, rel=0.04)
    assert inc[:, 2].var() == pytest.approx(0.02 * d**2, rel=0.04)


def test_rotation_in_place_and_turning_variances():
    p = OdometryParams(alpha1_rad2_per_rad2=0.1, alpha2_rad2_per_m2=0.0, alpha3_m2_per_m2=0.0,
                       alpha4_m2_per_rad2=0.0)
    n, w = 30000, 0.2
    gt = np.zeros((n + 1, 3))
    gt[:, 2] = np.angle(np.exp(1j * np.arange(n + 1) * w))
    odom = simulate_odometry(gt, p, np.random.default_rng(1))
    inc = _increments(odom, p)
    assert np.all(inc[:, 1] == 0) or np.abs(inc[:, 1]).max() < 1e-12  # no translation noise from alpha4 = 0
    total = inc[:, 0] + inc[:, 2]
    assert total.mean() == pytest.approx(w, abs=1e-3)
    assert total.var() == pytest.approx(0.1 * w**2, rel=0.04)
    # translation noise caused by rotation (alpha4): δtrans ~ N(0, alpha4 (δrot1² + δrot2²)); |δtrans| is half-normal
    p4 = OdometryParams(alpha1_rad2_per_rad2=0.0, alpha2_rad2_per_m2=0.0, alpha3_m2_per_m2=0.0,
                        alpha4_m2_per_rad2=0.05)
    inc4 = _increments(simulate_odometry(gt, p4, np.random.default_rng(2)), p4)
    assert np.mean(inc4[:, 1] ** 2) == pytest.approx(0.05 * w**2, rel=0.05)


def test_no_motion_no_drift_and_start():
    gt = np.tile([[2.0, 3.0, 1.0]], (50, 1))
    odom = simulate_odometry(gt, OdometryParams(), np.random.default_rng(0), start=(0.5, 0.0, 0.0))
    np.testing.assert_array_equal(odom, np.tile([[0.5, 0.0, 0.0]], (50, 1)))


def test_zero_alphas_reproduce_the_relative_motion():
    rng = np.random.default_rng(3)
    gt = np.cumsum(rng.normal(0, 0.05, (100, 3)), axis=0)
    gt[:, 2] = np.angle(np.exp(1j * gt[:, 2]))
    p = OdometryParams(0.0, 0.0, 0.0, 0.0)
    odom = simulate_odometry(gt, p, rng, start=gt[0])
    np.testing.assert_allclose(odom, gt, atol=1e-9)
    # decompose / recompose are inverse
    d = decompose(gt[:-1], gt[1:])
    np.testing.assert_allclose(recompose(gt[:-1], d), gt[1:], atol=1e-12)
    np.testing.assert_allclose(compose(gt[0], np.zeros(3)), gt[0])


def test_bad_alpha():
    with pytest.raises(ConfigError, match="alpha3"):
        OdometryParams(alpha3_m2_per_m2=-0.1)
