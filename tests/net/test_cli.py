import json

import pytest

from hybridloc.cli.main import main


def test_train_and_evaluate_commands(room_dataset, tmp_path, tiny_config):
    data = room_dataset(20)
    cfg = tiny_config("fusion", epochs=2)
    run = tmp_path / "run"
    assert main(["train", "--data", str(data), "--config", str(cfg), "--out", str(run), "--quiet"]) == 0
    rep = tmp_path / "rep"
    assert main(["evaluate", "--run", str(run), "--data", str(data), "--out", str(rep), "--mc-samples", "8",
                 "--quiet"]) == 0
    m = json.loads((rep / "metrics.json").read_text())
    assert m["n_frames"] == 20
    t = m["table2"]["val_fit"]["position"]
    assert set(t) == {"100", "90", "80", "70"} and t["100"]["count"] == 20
    assert t["100"]["mean"] >= 0 and t["70"]["count"] <= 20 and t["100"]["rmse"] >= t["100"]["mean"]
    assert m["table2"]["test_percentile"]["position"]["70"]["count"] == 14  # u <= 70th percentile of 20 values
    for f in ("report.md", "fig6_uncertainty_vs_error.png", "risk_coverage.png", "fig5_trajectory_00_te0.png",
              "modes_on_map.png"):
        assert (rep / f).is_file(), f
    assert "Table 2" in (rep / "report.md").read_text()
    mm = m["modes"]
    assert mm["K"] == 1 and mm["protocol"] == "val_fit" and mm["best_of_k_position"]["mean"] == t["100"]["mean"]
    assert mm["gate"]["70"]["gated_frames"] == m["table2"]["val_fit"]["joint_position"]["70"]["count"]


def test_train_and_evaluate_a_mixture(room_dataset, tmp_path, tiny_config):
    """K = 2 through the commands (train --modes 2): the report has the modes section and figure, Table 2 is
    on the top mode, the gate file has the weight floor."""
    import yaml

    data = room_dataset(16)
    cfg = tiny_config("scan", epochs=2)
    run = tmp_path / "run"
    assert main(["train", "--data", str(data), "--config", str(cfg), "--out", str(run), "--quiet", "--modes", "2"]) == 0
    assert yaml.safe_load((run / "config.yaml").read_text())["model"]["modes"] == 2
    assert json.loads((run / "gate.json").read_text())["weight_floor"] == 0.1
    rep = tmp_path / "rep"
    assert main(["evaluate", "--run", str(run), "--data", str(data), "--out", str(rep), "--mc-samples", "4",
                 "--quiet"]) == 0
    m = json.loads((rep / "metrics.json").read_text())
    mm = m["modes"]
    assert m["modes_k"] == 2 and mm["K"] == 2 and mm["weight_floor"] == 0.1
    assert mm["best_of_k_position"]["mean"] <= m["table2"]["val_fit"]["position"]["100"]["mean"]
    for p in ("100", "90", "80", "70"):
        hist = mm["gate"][p]["accepted_modes_histogram"]
        assert sum(hist.values()) == 16 and set(hist) == {"0", "1", "2"}
    assert (rep / "modes_on_map.png").is_file() and "## Mixture modes (K = 2" in (rep / "report.md").read_text()


def test_train_set_override_and_bad_override(room_dataset, tmp_path, tiny_config, capsys):
    import yaml

    data = room_dataset(8)
    cfg = tiny_config("scan", epochs=1)
    run = tmp_path / "run"
    assert main(["train", "--data", str(data), "--config", str(cfg), "--out", str(run), "--quiet",
                 "--set", "train.rotate_share=0.5", "--set", "model.dropout_p=0.4"]) == 0
    saved = yaml.safe_load((run / "config.yaml").read_text())
    assert saved["train"]["rotate_share"] == 0.5 and saved["model"]["dropout_p"] == 0.4
    assert main(["train", "--data", str(data), "--config", str(cfg), "--out", str(run), "--set", "dropout=1"]) == 1
    assert main(["train", "--data", str(data), "--config", str(cfg), "--out", str(run),
                 "--set", "train.nope=1"]) == 1
    assert "unknown field" in capsys.readouterr().err


def test_train_from_a_map_defaults_to_the_map_config(tmp_path):
    """``train --map`` without --config takes configs/net/map_k4.yaml (K = 4, log range, 'auto' wrap resolved
    from the laser: a 180° laser gets zero padding); shrunk here by --set to train in seconds."""
    import yaml

    from hybridloc.resources import resource_path

    lidar = tmp_path / "laser.yaml"
    lidar.write_text(yaml.safe_dump({"lidar": {"num_beams": 180, "angle_min_rad": -1.5707963, "range_max_m": 30.0,
                                               "angle_increment_rad": 0.017453293, "range_min_m": 0.1}}))
    run = tmp_path / "run"
    assert main(["train", "--map", str(resource_path("maps", "lab_small.yaml")), "--lidar", str(lidar),
                 "--out", str(run), "--quiet", "--epochs", "1", "--map-samples", "64", "8",
                 "--set", "model.scan_channels=[4, 8]", "--set", "model.token_dim=16",
                 "--set", "model.head_hidden=[16]", "--set", "train.map_share=0"]) == 0
    saved = yaml.safe_load((run / "config.yaml").read_text())
    assert saved["name"] == "map_k4" and saved["model"]["modes"] == 4 and saved["model"]["mode"] == "scan"
    assert saved["model"]["scan_range"] == "log" and saved["model"]["scan_wrap"] == "zeros"
    assert saved["model"]["scan_pool"] == 1  # 4 lowered: a 180-beam laser keeps >= 128 inputs


def test_fine_tuning_without_config_takes_the_runs_own(room_dataset, tmp_path, tiny_config):
    """``train --data D --init RUN`` without --config trains RUN's configuration (the shipped small.yaml would not
    load RUN's weights); --set still applies on top."""
    import yaml

    data = room_dataset(8)
    run = tmp_path / "run"
    assert main(["train", "--data", str(data), "--config", str(tiny_config("scan", epochs=1)), "--out", str(run),
                 "--quiet", "--modes", "2"]) == 0
    tuned = tmp_path / "tuned"
    assert main(["train", "--data", str(data), "--init", str(run), "--out", str(tuned), "--quiet",
                 "--set", "train.lr=0.001"]) == 0
    a, b = (yaml.safe_load((r / "config.yaml").read_text()) for r in (run, tuned))
    assert a["model"] == b["model"] and b["model"]["modes"] == 2 and b["train"]["lr"] == 0.001
    assert main(["train", "--data", str(data), "--init", str(run), "--out", str(tmp_path / "t2"), "--quiet",
                 "--config", "configs/net/small.yaml"]) == 1  # another architecture: a clear error


def test_evaluate_missing_run_is_one_line_error(tmp_path, capsys, room_dataset):
    data = room_dataset(4)
    rc = main(["evaluate", "--run", str(tmp_path / "none"), "--data", str(data), "--out", str(tmp_path / "r")])
    assert rc == 1
    assert "no config.yaml" in capsys.readouterr().err


@pytest.mark.slow
def test_train_under_torchrun_two_processes(room_dataset, tmp_path, tiny_config):
    """DDP with gloo on CPU: two ranks, rank 0 writes the run (about 10 s)."""
    import shutil
    import subprocess
    import sys
    from pathlib import Path

    torchrun = Path(sys.executable).with_name("torchrun")
    if not torchrun.exists():
        torchrun = shutil.which("torchrun")
    data = room_dataset(16)
    cfg = tiny_config("fusion", epochs=2)
    run = tmp_path / "run"
    r = subprocess.run([str(torchrun), "--nproc_per_node", "2", "--master_port", "29531", "-m", "hybridloc", "train",
                        "--data", str(data), "--config", str(cfg), "--out", str(run), "--quiet"],
                       capture_output=True, text=True, timeout=180)
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.count("trained 2 epochs") == 1
    assert (run / "best.pt").is_file() and (run / "gate.json").is_file()
    assert len((run / "train_log.csv").read_text().strip().splitlines()) == 3


def test_export_writes_the_runs_model_onnx_that_the_onnx_runtime_loads(room_dataset, tmp_path, tiny_config, capsys):
    """``hybridloc export --run RUN`` with no --out writes RUN/model.onnx, where ``load_predictor(RUN, "onnx")``
    (``--runtime onnx``) looks, and its predictions are those of the torch predictor for the same masks."""
    pytest.importorskip("onnxruntime")
    import numpy as np
    import torch

    from hybridloc.net.mc_dropout import draw_masks
    from hybridloc.net.runtime import load_predictor

    data = room_dataset(16)
    cfg = tiny_config("scan", epochs=1)
    run = tmp_path / "run"
    assert main(["train", "--data", str(data), "--config", str(cfg), "--out", str(run), "--quiet"]) == 0
    capsys.readouterr()
    assert main(["export", "--run", str(run)]) == 0
    assert capsys.readouterr().out.strip().endswith("model.onnx") and (run / "model.onnx").is_file()
    onnx_pred, torch_pred = load_predictor(run, "onnx", mc_samples=4), load_predictor(run, "torch", mc_samples=4)
    masks = draw_masks(torch_pred.model, 4, 1, torch.Generator().manual_seed(2))
    torch_pred.generator = torch.Generator().manual_seed(2)
    onnx_pred.draw_masks = lambda _t: masks.numpy()
    r = np.linspace(0.5, 3.0, onnx_pred.lidar.num_beams).astype(np.float32)
    a, b = torch_pred.predict(None, r), onnx_pred.predict(None, r)
    np.testing.assert_allclose(b.pose, a.pose, rtol=1e-5, atol=1e-5)
    assert b.u_p == pytest.approx(a.u_p, rel=1e-3)
