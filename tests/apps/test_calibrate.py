"""``hybridloc calibrate`` end to end on a short simulated sequence (the written config loads through the
schema and replay accepts it; a sequence without ground truth is refused naming it), and the rule that
chooses among the candidate configs."""

import pytest

from hybridloc.cli.main import main
from hybridloc.schema import load_config


@pytest.fixture(scope="module")
def seq(tmp_path_factory):
    from hybridloc.apps.demo import demo_sequence

    return demo_sequence(tmp_path_factory.mktemp("cal"), seed=3, frames=80, progress=False)


def test_calibrate_writes_a_config_replay_accepts(seq, tmp_path, capsys):
    out = tmp_path / "cal.yaml"
    assert main(["calibrate", "--sequence", str(seq), "--out", str(out), "--quiet", "--max-scans", "40"]) == 0
    text = capsys.readouterr().out
    assert "odometry noise: alpha1" in text and "held-out second half" in text and "chosen by tracking" in text
    cfg = load_config(out)
    assert cfg.mcl.motion.alpha3 > 0 and 0 < cfg.mcl.likelihood.z_hit <= 1
    assert main(["replay", "--sequence", str(seq), "--config", str(out), "--method", "mcl", "--quiet",
                 "--out", str(tmp_path / "r")]) == 0


def test_calibrate_needs_ground_truth(tmp_path, capsys):
    import numpy as np

    from hybridloc.formats import write_sequence
    from hybridloc.sensors import LidarSpec

    lidar = LidarSpec(num_beams=8)
    p = write_sequence(tmp_path / "nogt", lidar, None, None, np.arange(50) * 0.1, np.ones((50, 8), np.float32),
                       np.zeros((50, 3)))
    assert main(["calibrate", "--sequence", str(p), "--out", str(tmp_path / "x.yaml"), "--quiet"]) == 1
    assert "needs ground truth" in capsys.readouterr().err and not (tmp_path / "x.yaml").exists()


def _fig(rel, p95, mx):
    return {"rel_trans_m": rel, "pos_p95_m": p95, "pos_max_m": mx, "pos_mean_m": 0.1}


def test_choose_takes_the_best_candidate_that_worsens_no_guarded_figure():
    from hybridloc.apps.calibrate import choose

    base = _fig(0.040, 0.20, 0.40)
    # 1: best relation error but a worse maximum; 2: better, no figure worse; 3: better still, worse p95
    figs = [base, _fig(0.030, 0.18, 0.41), _fig(0.035, 0.20, 0.40), _fig(0.033, 0.21, 0.30)]
    assert choose(figs) == 2
    assert choose([base, _fig(0.030, 0.18, 0.41)]) == 0  # nothing qualifies: the base is kept
    assert choose([base, _fig(0.040, 0.10, 0.10)]) == 0  # the same score is not better
    assert choose([base, _fig(float("nan"), 0.1, 0.1), _fig(0.039, float("nan"), 0.1)]) == 0


def test_choose_falls_back_to_the_mean_position_error_without_relations():
    from hybridloc.apps.calibrate import choose

    base = {"pos_mean_m": 0.10, "pos_p95_m": 0.2, "pos_max_m": 0.4}
    assert choose([base, {"pos_mean_m": 0.08, "pos_p95_m": 0.2, "pos_max_m": 0.4},
                   {"pos_mean_m": 0.05, "pos_p95_m": 0.2, "pos_max_m": 0.5}]) == 1
    nan_rel = dict(base, rel_trans_m=float("nan"))
    assert choose([nan_rel, {"rel_trans_m": float("nan"), "pos_mean_m": 0.09, "pos_p95_m": 0.2, "pos_max_m": 0.4}]) == 1
