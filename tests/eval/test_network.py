"""The network evaluation on literal arrays: Table 2 Markdown, the mixture-mode metrics, the frames of the modes
figure (the evaluation itself: tests/net/test_cli.py)."""

import numpy as np
import pytest

from hybridloc.eval import metrics as M
from hybridloc.eval.network import table2_markdown


def test_table2_markdown_rows():
    pe = np.array([0.1, 0.2, 0.3, 0.4, 5.0])
    u = np.array([1.0, 2.0, 3.0, 4.0, 10.0])
    t = M.table2(pe, pe * 10, u, u, {100: np.inf, 80: 4.0}, {100: np.inf, 80: 4.0})
    lines = table2_markdown(t).splitlines()
    assert lines[0] == "| | | 100% th. | 80% th. |"
    assert "| Position (m) | Min | 0.100 | 0.100 |" in lines
    assert "|  | **Mean** | 1.200 | 0.250 |" in lines and "|  | **Mean** | 12.000 | 2.500 |" in lines
    assert lines.count("| | kept | 5 (100%) | 4 (80%) |") == 2
    assert lines[-1] == "| Joint gate | pos. mean (m) | 1.200 (5) | 0.250 (4) |"


def _mode_arrays():
    """Two frames, K = 2, truth at the origin heading 0. Frame 0: mode 0 at 1 m (σ_p = 1 m: within 2σ), mode 1 at
    5 m; frame 1: mode 0 at 3 m (σ_p = 1 m: outside), mode 1 at 0.5 m, heading off by 0.3 rad (σ_θ = 0.1 rad)."""
    mode_pose = np.array([[[1.0, 0.0, 0.0], [5.0, 0.0, 0.0]], [[0.0, 3.0, 0.0], [0.5, 0.0, 0.3]]])
    return {"mode_pose": mode_pose, "mode_u_p": np.ones((2, 2)), "mode_u_q": np.full((2, 2), 0.01),
            "mode_weight": np.array([[0.7, 0.3], [0.6, 0.4]])}, np.zeros((2, 3))


def test_mode_errors_and_mode_metrics_on_literal_arrays():
    from hybridloc.eval.network import mode_errors, mode_metrics

    a, gt = _mode_arrays()
    pe, he = mode_errors(a["mode_pose"], gt)
    np.testing.assert_allclose(pe, [[1.0, 5.0], [3.0, 0.5]])
    np.testing.assert_allclose(he, [[0.0, 0.0], [0.0, 0.3]])
    m = mode_metrics(a, gt, {100: (np.inf, np.inf), 70: (2.0, 1.0)}, weight_floor=0.35)
    assert m["K"] == 2 and m["best_of_k_position"]["mean"] == 0.75
    g = m["gate"][100]  # every mode with weight >= 0.35 accepted: frame 0 mode 0 (near), frame 1 both (none near)
    assert g["gated_frames"] == 2 and g["accepted_modes_histogram"] == {0: 0, 1: 1, 2: 1}
    assert g["accepted_modes_mean"] == 1.5
    assert g["truth_within_2sigma_gated"] == 0.5  # frame 1: mode 1 is 0.5 m off but its heading is 3σ off
    assert g["position_only_within_2sigma_gated"] == 1.0
    assert g["best_accepted_position"]["mean"] == (1.0 + 0.5) / 2
    m2 = mode_metrics(a, gt, {70: (0.5, 1.0)}, weight_floor=0.0)  # u_p = 1 > 0.5: nothing accepted
    assert m2["gate"][70]["gated_frames"] == 0 and np.isnan(m2["gate"][70]["truth_within_2sigma_gated"])
    assert m2["gate"][70]["truth_within_2sigma_all"] == 0.0
    w = a["mode_weight"]
    assert m["weight_entropy_mean"] == pytest.approx(np.mean(-(w * np.log(w)).sum(1)))
    assert m["mode_spread_m_mean"] == pytest.approx((4.0 + np.hypot(0.5, 3.0)) / 2)


def test_aliased_frames_pick_disagreeing_modes_apart_in_time():
    from hybridloc.eval.network import aliased_frames

    n = 100
    mp = np.zeros((n, 2, 3))
    mp[:, 1, 0] = np.linspace(0, 1, n)  # the modes drift apart slowly: the largest split at the end
    mp[40, 1, 0] = 8.0
    acc = np.ones((n, 2), bool)
    idx, why = aliased_frames(mp, acc, np.zeros(n), n=3, min_gap=25)
    assert why == "mode disagreement" and idx.tolist() == [40, 74, 99]
    acc[:, 1] = False  # one accepted mode per frame: fall back to the top-mode error
    err = np.zeros(n)
    err[[10, 12, 60]] = [3.0, 2.0, 1.0]
    idx, why = aliased_frames(mp, acc, err, n=6, min_gap=5)
    assert why == "top-mode error" and idx.tolist() == [10, 60]


def test_modes_markdown_lists_each_gate():
    from hybridloc.eval.network import mode_metrics, modes_markdown

    a, gt = _mode_arrays()
    mm = dict(mode_metrics(a, gt, {100: (np.inf, np.inf), 70: (2.0, 1.0)}, 0.35), protocol="val_fit")
    lines = modes_markdown(mm, 2.0)
    assert lines[0].startswith("## Mixture modes (K = 2; gate: val_fit thresholds, weight floor 0.35)")
    assert any(x.startswith("| 100% th. | 2 (100%) | 0.500 | 0.500 | 1.000 | 1.50 (0: 0, 1: 1, 2: 1) | 0.750 |")
               for x in lines), lines
