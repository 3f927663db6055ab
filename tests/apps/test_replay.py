"""Issue 6 acceptance on the shipped network: a kidnapped replay in the restaurant recovers (with torch, and
with the network exported and run by onnxruntime); the TUM files read back with evo and evo's APE equals
metrics.json; a scan-only localizer runs with img=None."""

import json

import numpy as np
import pytest

from hybridloc.apps.demo import demo_sequence, shipped_model
from hybridloc.apps.replay import replay
from hybridloc.formats import read_sequence


@pytest.fixture(scope="module")
def demo_seq(tmp_path_factory):
    return read_sequence(demo_sequence(tmp_path_factory.mktemp("demo"), seed=0, frames=320, progress=False))


@pytest.fixture(scope="module")
def kidnapped(demo_seq, tmp_path_factory):
    out = tmp_path_factory.mktemp("replay")
    return replay(demo_seq, out, method="hybrid", model=shipped_model(), kidnaps=1, seed=0, progress=False)


def test_kidnapped_replay_recovers(kidnapped):
    m = kidnapped.metrics
    assert m["kidnaps"] == 1 and m["recovered"] == 1, m["events"]
    assert m["events"][0]["time_to_recover_s"] <= 5.0
    assert m["false_reinits"] == 0
    # the last second is tracked to a few centimetres
    pos = np.hypot(*(kidnapped.run.est[-8:, :2] - kidnapped.stream.gt[-8:, :2]).T)
    assert pos.max() < 0.15
    for f in ("estimate.tum", "groundtruth.tum", "metrics.json", "trajectory.png", "errors.png"):
        assert (kidnapped.out / f).is_file(), f
    assert json.loads((kidnapped.out / "metrics.json").read_text())["recovered"] == 1


def test_kidnapped_replay_recovers_through_the_onnx_runtime(demo_seq, tmp_path):
    """The same replay with the network run by onnxruntime (RUN/model.onnx beside RUN/gate.json)."""
    pytest.importorskip("onnxruntime")
    import shutil
    from pathlib import Path

    from hybridloc.net.export import export_onnx

    run = tmp_path / "run"
    run.mkdir()
    shutil.copy(Path(shipped_model()) / "gate.json", run / "gate.json")
    export_onnx(shipped_model(), run / "model.onnx")
    rep = replay(demo_seq, tmp_path / "out", method="hybrid", model=run, kidnaps=1, seed=0, progress=False,
                 runtime="onnx")
    m = rep.metrics
    assert m["kidnaps"] == 1 and m["recovered"] == 1 and m["false_reinits"] == 0, m["events"]
    assert m["events"][0]["time_to_recover_s"] <= 5.0
    pos = np.hypot(*(rep.run.est[-8:, :2] - rep.stream.gt[-8:, :2]).T)
    assert pos.max() < 0.15


def test_evo_reads_the_tum_files_and_agrees(kidnapped):
    from evo.core import metrics, sync
    from evo.tools import file_interface

    est = file_interface.read_tum_trajectory_file(str(kidnapped.out / "estimate.tum"))
    ref = file_interface.read_tum_trajectory_file(str(kidnapped.out / "groundtruth.tum"))
    ref, est = sync.associate_trajectories(ref, est, max_diff=1e-6)
    ape = metrics.APE(metrics.PoseRelation.translation_part)
    ape.process_data((ref, est))
    ours = kidnapped.metrics["position_error_m"]
    assert est.num_poses == ours["count"]
    assert ape.get_statistic(metrics.StatisticsType.rmse) == pytest.approx(ours["rmse"], rel=1e-6)
    assert ape.get_statistic(metrics.StatisticsType.max) == pytest.approx(ours["max"], rel=1e-6)


def test_scan_only_localizer_runs_with_no_image(demo_seq, tmp_path):
    from hybridloc.grid import load_map
    from hybridloc.hybrid import GateParams, HybridLocalizer, HybridParams
    from hybridloc.net import Gate, Predictor
    from hybridloc.net.data import FrameArrays
    from hybridloc.net.params import ModelParams, NetParams, TrainParams
    from hybridloc.net.train import train_arrays

    n = len(demo_seq)
    idx = np.arange(n)
    arr = FrameArrays(None, np.asarray(demo_seq.ranges[idx]), np.asarray(demo_seq.gt[idx]), np.zeros(n, np.int64),
                      [demo_seq.name], demo_seq.lidar, None)
    params = NetParams(model=ModelParams(mode="scan", scan_channels=(8, 16), scan_kernel=3, token_dim=16,
                                         attention_heads=2, head_hidden=(16,)),
                       train=TrainParams(epochs=2, batch_size=32, warmup_epochs=1, num_threads=1), name="scan-test")
    train_arrays(arr, arr, params, tmp_path / "run", seed=0, progress=False, gate_mc_samples=4)
    pred = Predictor.load(tmp_path / "run", mc_samples=8, seed=0)
    assert pred.mode == "scan"
    loc = HybridLocalizer(load_map(demo_seq.map_path), pred, Gate.load(tmp_path / "run", 100), demo_seq.lidar,
                          params=HybridParams(gate=GateParams(enabled=False)), rng=np.random.default_rng(0))
    for k in range(40):
        f = demo_seq[k]
        e = loc.step(None, f.scan, f.odom, stamp=f.t)  # no camera at all
        assert e.network_pose is not None and "no_image" not in e.flags
        assert np.all(np.isfinite(e.pose)) and np.all(np.isfinite(e.cov))
    assert e.status != "uninitialized" and loc.events[0]["reason"].startswith("init: first accepted network pose")


def test_fusion_network_without_image_falls_back_to_mcl(demo_seq):
    from hybridloc.hybrid import HybridLocalizer

    loc = HybridLocalizer.from_config(demo_seq.map_path, shipped_model(), seed=0)
    f = demo_seq[0]
    e = loc.step(None, f.scan, f.odom)
    assert "no_image" in e.flags and e.network_pose is None and e.status == "uninitialized"
