"""``hybridloc calibrate`` end to end on a short simulated sequence: the written config loads through the
schema and replay accepts it; a sequence without ground truth is refused naming it."""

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
