"""The gate per mode (issue 16): thresholds on each mode's u_p / u_q plus a weight floor; one-mode
predictions keep the old rule; gate.json with and without the floor. Also Prediction.modes and the top-mode
choice (torch-free)."""

import json

import numpy as np
import pytest

from hybridloc.errors import CheckpointError, ConfigError, InputError
from hybridloc.net.gate import DEFAULT_WEIGHT_FLOOR, Gate, fit_gate_file
from hybridloc.net.prediction import ModePrediction, Prediction, select_top


def _mode(x, u_p, u_q, w):
    return ModePrediction(np.array([x, 0.0, 0.0]), u_p, u_q, u_p / 2, u_p / 2, u_q / 2, u_q / 2, u_q, w)


def _pred(modes, top=0):
    return Prediction.from_modes(tuple(modes), top)


def test_hand_made_prediction_has_one_mode_of_weight_one():
    p = Prediction(np.array([1.0, 2.0, 0.5]), 0.4, 0.01, 0.1, 0.3, 0.004, 0.006, 0.01)
    assert len(p.modes) == 1 and p.top_mode == 0 and p.modes[0].weight == 1.0
    np.testing.assert_array_equal(p.modes[0].pose, p.pose)
    assert p.modes[0].u_p == 0.4 and p.modes[0].heading_var_rad2 == 0.01
    assert p.modes[0].pose is not p.pose
    q = _pred([_mode(0, 1, 0.1, 0.3), _mode(5, 2, 0.2, 0.7)], top=1)
    assert q.u_p == 2 and q.pose[0] == 5 and q.top_mode == 1
    np.testing.assert_allclose(q.weights, [0.3, 0.7])


def test_select_top_prefers_finite_modes():
    pose = np.zeros((4, 3, 3))
    pose[1, 2] = np.nan  # the heaviest mode of frame 1 has no pose: the next one is top
    pose[3] = np.nan
    w = np.array([[0.2, 0.5, 0.3], [0.1, 0.2, 0.7], [np.nan, np.nan, np.nan], [0.2, 0.5, 0.3]])
    pose[2, 0] = np.nan  # NaN weights: the first mode with a finite pose
    np.testing.assert_array_equal(select_top(pose, w), [1, 1, 1, 0])


def test_one_mode_prediction_keeps_the_old_rule():
    g = Gate(1.0, 0.1, 70, weight_floor=0.5)
    ok = Prediction(np.zeros(3), 0.9, 0.05, 0.4, 0.5, 0.02, 0.03, 0.05)
    bad = Prediction(np.zeros(3), 1.1, 0.05, 0.4, 0.7, 0.02, 0.03, 0.05)
    assert g.accept(ok) and g.accepted_modes(ok) == (0,)
    assert not g.accept(bad) and g.accepted_modes(bad) == ()
    # the top fields decide (code that edits them, e.g. fault injection, is honoured)
    ok.u_p = float("nan")
    assert not g.accept(ok)


def test_accepted_modes_by_thresholds_and_floor_highest_weight_first():
    g = Gate(1.0, 0.1, 70, weight_floor=0.1)
    p = _pred([_mode(0, 0.5, 0.05, 0.25), _mode(1, 0.5, 0.05, 0.6), _mode(2, 2.0, 0.05, 0.1),
               _mode(3, 0.5, 0.2, 0.0), _mode(4, 0.5, 0.05, 0.05)], top=1)
    # mode 2: u_p over; mode 3: u_q over; mode 4: under the floor
    assert g.accepted_modes(p) == (1, 0) and g.accept(p)
    assert Gate(1.0, 0.1, 70, weight_floor=0.0).accepted_modes(p) == (1, 0, 4)
    tie = _pred([_mode(0, 0.5, 0.05, 0.5), _mode(1, 0.5, 0.05, 0.5)])
    assert g.accepted_modes(tie) == (0, 1)
    none = _pred([_mode(0, 5.0, 0.05, 0.5), _mode(1, 0.5, 0.05, 0.05)])
    assert g.accepted_modes(none) == () and not g.accept(none)
    nan = _pred([_mode(0, 0.5, 0.05, float("nan")), _mode(1, float("nan"), 0.05, 0.5)])
    assert g.accepted_modes(nan) == ()
    with pytest.raises(ConfigError, match="weight_floor"):
        Gate(1.0, 0.1, 70, weight_floor=1.5)


def test_accept_mode_arrays():
    g = Gate(1.0, 0.1, 70, weight_floor=0.2)
    u_p = np.array([[0.5, 2.0], [0.5, 0.5]])
    u_q = np.array([[0.05, 0.05], [0.5, 0.05]])
    w = np.array([[0.9, 0.1], [0.5, 0.15]])
    np.testing.assert_array_equal(g.accept_mode_arrays(u_p, u_q, w), [[True, False], [False, False]])
    np.testing.assert_array_equal(g.accept_mode_arrays(u_p[:, :1], u_q[:, :1], np.ones((2, 1))), [[True], [False]])
    with pytest.raises(InputError, match="accept_mode_arrays"):
        g.accept_mode_arrays(u_p[0], u_q[0], w[0])


def test_gate_file_floor_written_and_old_files_load_with_floor_zero(tmp_path):
    g = np.random.default_rng(0)
    u_p, u_q = g.exponential(size=200), g.exponential(size=200)
    fit_gate_file(tmp_path, u_p, u_q, weight_floor=0.15)
    d = json.loads((tmp_path / "gate.json").read_text())
    assert d["weight_floor"] == 0.15 and d["fitted_on_mode"] == "top"
    gate = Gate.load(tmp_path, 80)
    assert gate.weight_floor == 0.15 and gate.u_p_max == pytest.approx(np.percentile(u_p, 80))
    assert Gate.fit(u_p, u_q, 80).weight_floor == DEFAULT_WEIGHT_FLOOR
    del d["weight_floor"]  # a file from before the floor
    (tmp_path / "gate.json").write_text(json.dumps(d))
    assert Gate.load(tmp_path, 80).weight_floor == 0.0
    for bad in ("x", -0.1, 2, True):
        d["weight_floor"] = bad
        (tmp_path / "gate.json").write_text(json.dumps(d))
        with pytest.raises(CheckpointError, match="weight_floor"):
            Gate.load(tmp_path, 80)
    with pytest.raises(ConfigError, match="weight_floor"):
        fit_gate_file(tmp_path, u_p, u_q, weight_floor=-1.0)
