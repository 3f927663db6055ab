"""The seed paper's Table 2 (hybridloc.eval.metrics) on literal values."""

import numpy as np
import pytest

from hybridloc.errors import InputError
from hybridloc.eval import metrics as M


def test_table2_on_literal_values():
    pe = np.array([0.1, 0.2, 0.3, 0.4, 5.0])
    oe = np.array([1.0, 2.0, 50.0, 3.0, 4.0])
    up = np.array([1.0, 2.0, 3.0, 4.0, 10.0])  # the big position error has the largest u_p
    uq = np.array([1.0, 2.0, 9.0, 3.0, 4.0])
    th = {100: np.inf, 80: 4.0}
    t = M.table2(pe, oe, up, uq, th, {100: np.inf, 80: 4.0})
    rmse = np.sqrt(np.mean(pe ** 2))
    assert t["position"][100] == {"count": 5, "min": 0.1, "median": 0.3, "max": 5.0, "mean": pytest.approx(1.2),
                                  "rmse": pytest.approx(rmse), "kept_share": 1.0, "threshold": None}
    g = t["position"][80]
    assert g["count"] == 4 and g["max"] == 0.4 and g["mean"] == pytest.approx(0.25) and g["kept_share"] == 0.8
    assert g["threshold"] == 4.0
    o = t["orientation"][80]
    assert o["count"] == 4 and o["max"] == 4.0 and o["mean"] == pytest.approx(2.5)
    j = t["joint_position"][80]  # both: drops frame 2 (u_q) and frame 4 (u_p)
    assert j["count"] == 3 and j["mean"] == pytest.approx((0.1 + 0.2 + 0.4) / 3) and "threshold" not in j
    r = M.reduction(t["position"][100], t["position"][80])
    assert r["mean"] == pytest.approx(1 - 0.25 / 1.2) and r["max"] == pytest.approx(1 - 0.4 / 5.0)
    assert r["median"] == pytest.approx(1 - 0.25 / 0.3)


def test_protocols_test_percentile_keeps_share():
    g = np.random.default_rng(0)
    u = g.exponential(size=1000)
    e = u + g.normal(0, 0.1, 1000)
    t = M.table2_protocols(np.abs(e), np.abs(e), u, u, None, None)
    assert "val_fit" not in t
    assert t["test_percentile"]["position"][70]["kept_share"] == pytest.approx(0.70, abs=0.001)
    assert t["test_percentile"]["position"][90]["count"] == 900
    v = M.table2_protocols(np.abs(e), np.abs(e), u, u, {100: np.inf, 90: 0.0}, {100: np.inf, 90: 0.0})
    assert v["val_fit"]["position"][90]["count"] == 0 and np.isnan(v["val_fit"]["position"][90]["mean"])


def test_bad_input():
    with pytest.raises(InputError):
        M.table2(np.zeros(3), np.zeros(2), np.zeros(3), np.zeros(3), {100: np.inf}, {100: np.inf})
    with pytest.raises(InputError):
        M.percentile_thresholds([np.nan, 1.0])
    assert M.percentile_thresholds([1.0, 2.0, 3.0], (100, 50)) == {100: float("inf"), 50: 2.0}


def test_threshold_bands():
    u = np.array([0.5, 1.0, 1.5, 2.5, 3.5])
    b = M.threshold_bands(u, {100: np.inf, 90: 3.0, 80: 2.0, 70: 1.0})
    np.testing.assert_array_equal(b, [0, 0, 1, 2, 3])  # u == threshold is kept (band of that level)
