import math

import numpy as np
import pytest
from scipy import stats

from hybridloc.errors import InputError
from hybridloc.eval import metrics as M


def test_errors_hand_computed():
    pred = np.array([[3.0, 4.0, np.pi - 0.1], [0.0, 0.0, 0.0]])
    gt = np.array([[0.0, 0.0, -np.pi + 0.1], [1.0, 0.0, np.radians(30)]])
    np.testing.assert_allclose(M.position_errors(pred, gt), [5.0, 1.0])
    np.testing.assert_allclose(M.orientation_errors_deg(pred, gt), [np.degrees(0.2), 30.0])
    with pytest.raises(InputError):
        M.position_errors(pred, gt[:1])


def test_table2_on_literal_values():
    pe = np.array([0.1, 0.2, 0.3, 0.4, 5.0])
    oe = np.array([1.0, 2.0, 50.0, 3.0, 4.0])
    up = np.array([1.0, 2.0, 3.0, 4.0, 10.0])  # the big position error has the largest u_p
    uq = np.array([1.0, 2.0, 9.0, 3.0, 4.0])
    th = {100: np.inf, 80: 4.0}
    t = M.table2(pe, oe, up, uq, th, {100: np.inf, 80: 4.0})
    assert t["position"][100] == {"n": 5, "min": 0.1, "median": 0.3, "max": 5.0, "mean": pytest.approx(1.2),
                                  "kept_share": 1.0, "threshold": None}
    g = t["position"][80]
    assert g["n"] == 4 and g["max"] == 0.4 and g["mean"] == pytest.approx(0.25) and g["kept_share"] == 0.8
    o = t["orientation"][80]
    assert o["n"] == 4 and o["max"] == 4.0 and o["mean"] == pytest.approx(2.5)
    j = t["joint_position"][80]  # both: drops frame 2 (u_q) and frame 4 (u_p)
    assert j["n"] == 3 and j["mean"] == pytest.approx((0.1 + 0.2 + 0.4) / 3)
    r = M.reduction(t["position"][100], t["position"][80])
    assert r["mean"] == pytest.approx(1 - 0.25 / 1.2) and r["max"] == pytest.approx(1 - 0.4 / 5.0)


def test_protocols_test_percentile_keeps_share():
    g = np.random.default_rng(0)
    u = g.exponential(size=1000)
    e = u + g.normal(0, 0.1, 1000)
    t = M.table2_protocols(np.abs(e), np.abs(e), u, u, None, None)
    assert "val_fit" not in t
    assert t["test_percentile"]["position"][70]["kept_share"] == pytest.approx(0.70, abs=0.001)
    assert t["test_percentile"]["position"][90]["n"] == 900


def test_spearman_matches_scipy_with_ties():
    g = np.random.default_rng(1)
    a = g.integers(0, 10, 200).astype(float)
    b = a + g.integers(0, 5, 200)
    assert M.spearman(a, b) == pytest.approx(stats.spearmanr(a, b).statistic, rel=1e-12)
    assert M.spearman([1, 2, 3], [3, 2, 1]) == pytest.approx(-1.0)
    assert math.isnan(M.spearman([1, 1, 1], [1, 2, 3]))


def test_risk_coverage_and_aurc_hand_computed():
    u = np.array([0.3, 0.1, 0.2])
    e = np.array([3.0, 1.0, 2.0])
    cov, risk = M.risk_coverage(u, e)
    np.testing.assert_allclose(cov, [1 / 3, 2 / 3, 1.0])
    np.testing.assert_allclose(risk, [1.0, 1.5, 2.0])
    a = M.aurc(u, e)
    assert a["aurc"] == pytest.approx(1.5) and a["oracle"] == pytest.approx(1.5) and a["random"] == 2.0
    # reversed ranking: risk 3, 2.5, 2 -> 2.5
    assert M.aurc(-u, e)["aurc"] == pytest.approx(2.5)


def test_calibration_of_gaussian_samples():
    g = np.random.default_rng(2)
    n = 20000
    var = g.uniform(0.01, 1.0, n)  # total variance of a 2-D isotropic Gaussian
    e2 = g.normal(0, np.sqrt(var / 2)[:, None], (n, 2))
    c = M.calibration(np.hypot(e2[:, 0], e2[:, 1]), var, dims=2)
    assert c["within_1sigma"] == pytest.approx(c["expected_1sigma"], abs=0.01)
    assert c["within_2sigma"] == pytest.approx(c["expected_2sigma"], abs=0.005)
    e1 = np.abs(g.normal(0, np.sqrt(var)))
    c1 = M.calibration(e1, var, dims=1)
    assert c1["within_1sigma"] == pytest.approx(0.6827, abs=0.01)
    assert c1["within_2sigma"] == pytest.approx(0.9545, abs=0.005)


def test_empty_and_bad_input():
    s = M.error_summary(np.zeros(0))
    assert s["n"] == 0 and math.isnan(s["mean"])
    with pytest.raises(InputError):
        M.table2(np.zeros(3), np.zeros(2), np.zeros(3), np.zeros(3), {100: np.inf}, {100: np.inf})
    with pytest.raises(InputError):
        M.percentile_thresholds([np.nan, 1.0])


def test_threshold_bands():
    u = np.array([0.5, 1.0, 1.5, 2.5, 3.5])
    b = M.threshold_bands(u, {100: np.inf, 90: 3.0, 80: 2.0, 70: 1.0})
    np.testing.assert_array_equal(b, [0, 0, 1, 2, 3])  # u == threshold is kept (band of that level)
