"""hybridloc.stats: pose errors, the one error-statistics API, rank correlation, risk-coverage, calibration."""

import math

import numpy as np
import pytest
from scipy import stats as scipy_stats

from hybridloc import stats as S
from hybridloc.errors import InputError


def test_errors_hand_computed():
    pred = np.array([[3.0, 4.0, np.pi - 0.1], [0.0, 0.0, 0.0]])
    gt = np.array([[0.0, 0.0, -np.pi + 0.1], [1.0, 0.0, np.radians(30)]])
    np.testing.assert_allclose(S.position_errors(pred, gt), [5.0, 1.0])
    np.testing.assert_allclose(S.orientation_errors_deg(pred, gt), [np.degrees(0.2), 30.0])
    with pytest.raises(InputError):
        S.position_errors(pred, gt[:1])
    with pytest.raises(InputError):
        S.orientation_errors_deg(pred[:, :2], gt[:, :2])


def test_pose_errors_wrap_at_pi_and_take_a_single_pose():
    est = np.array([[0.0, 0.0, np.deg2rad(179.0)], [3.0, 4.0, 0.0]])
    gt = np.array([[0.0, 0.0, np.deg2rad(-179.0)], [0.0, 0.0, 0.5]])
    pos, yaw = S.pose_errors(est, gt)
    np.testing.assert_allclose(pos, [0.0, 5.0])
    np.testing.assert_allclose(yaw, [2.0, np.rad2deg(0.5)])
    p1, y1 = S.pose_errors([1.0, 1.0, np.pi], [1.0, 0.0, -np.pi])
    assert p1.shape == (1,) and p1[0] == 1.0 and y1[0] == pytest.approx(0.0, abs=1e-12)


def test_error_stats_keys_and_values():
    s = S.error_stats(np.array([1.0, 2.0, 3.0, 4.0]))
    assert tuple(s) == S.STAT_KEYS
    assert (s["count"], s["min"], s["median"], s["max"], s["mean"]) == (4, 1.0, 2.5, 4.0, 2.5)
    assert s["rmse"] == pytest.approx(np.sqrt(7.5))


def test_error_stats_leaves_out_non_finite_and_empty_is_nan():
    s = S.error_stats([1.0, np.nan, 3.0, np.inf])
    assert s["count"] == 2 and s["mean"] == 2.0 and s["max"] == 3.0
    e = S.error_stats(np.zeros(0))
    assert e["count"] == 0 and all(math.isnan(e[k]) for k in S.STAT_KEYS[1:])
    with pytest.raises(InputError):
        S.error_stats(np.zeros((2, 2)))


def test_spearman_matches_scipy_with_ties():
    g = np.random.default_rng(1)
    a = g.integers(0, 10, 200).astype(float)
    b = a + g.integers(0, 5, 200)
    assert S.spearman(a, b) == pytest.approx(scipy_stats.spearmanr(a, b).statistic, rel=1e-12)
    assert S.spearman([1, 2, 3], [3, 2, 1]) == pytest.approx(-1.0)
    assert math.isnan(S.spearman([1, 1, 1], [1, 2, 3]))
    assert math.isnan(S.spearman([1.0], [2.0]))
    with pytest.raises(InputError):
        S.spearman([1, 2, 3], [1, 2])


def test_risk_coverage_and_aurc_hand_computed():
    u = np.array([0.3, 0.1, 0.2])
    e = np.array([3.0, 1.0, 2.0])
    cov, risk = S.risk_coverage(u, e)
    np.testing.assert_allclose(cov, [1 / 3, 2 / 3, 1.0])
    np.testing.assert_allclose(risk, [1.0, 1.5, 2.0])
    a = S.aurc(u, e)
    assert a["aurc"] == pytest.approx(1.5) and a["oracle"] == pytest.approx(1.5) and a["random"] == 2.0
    assert a["excess"] == pytest.approx(0.0)
    # reversed ranking: risk 3, 2.5, 2 -> 2.5
    assert S.aurc(-u, e)["aurc"] == pytest.approx(2.5)
    assert math.isnan(S.aurc([], [])["aurc"])


def test_calibration_of_gaussian_samples():
    g = np.random.default_rng(2)
    n = 20000
    var = g.uniform(0.01, 1.0, n)  # total variance of a 2-D isotropic Gaussian
    e2 = g.normal(0, np.sqrt(var / 2)[:, None], (n, 2))
    c = S.calibration(np.hypot(e2[:, 0], e2[:, 1]), var, dims=2)
    assert c["within_1sigma"] == pytest.approx(c["expected_1sigma"], abs=0.01)
    assert c["within_2sigma"] == pytest.approx(c["expected_2sigma"], abs=0.005)
    e1 = np.abs(g.normal(0, np.sqrt(var)))
    c1 = S.calibration(e1, var, dims=1)
    assert c1["within_1sigma"] == pytest.approx(0.6827, abs=0.01)
    assert c1["within_2sigma"] == pytest.approx(0.9545, abs=0.005)
    with pytest.raises(InputError):
        S.calibration(e1, var, dims=3)
