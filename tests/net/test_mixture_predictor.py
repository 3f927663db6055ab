"""Predictor and checkpoints of a mixture network (K > 1): per-mode fields by the formula, the top mode,
NaN passed through, K mismatches named."""

import dataclasses
import shutil

import numpy as np
import pytest
import torch
import yaml
from netroom import LIDAR, room_poses, room_ranges

from hybridloc.errors import CheckpointError, InputError
from hybridloc.net import Gate, Prediction, Predictor
from hybridloc.net.data import FrameArrays, scan_tensor
from hybridloc.net.mc_dropout import draw_masks, mc_mixture_moments, sample_cached
from hybridloc.net.train import train_arrays


@pytest.fixture(scope="module")
def k2_run(tmp_path_factory):
    from hybridloc.net.params import ModelParams, NetParams, TrainParams

    poses = room_poses(24, 0)
    arr = FrameArrays(None, room_ranges(poses), poses, np.zeros(24, dtype=np.int64), ["room"], LIDAR, None)
    params = NetParams(model=ModelParams(mode="scan", scan_channels=(4, 8), scan_kernel=3, token_dim=16,
                                         attention_heads=2, dropout_p=0.25, head_hidden=(16,), modes=2),
                       train=TrainParams(epochs=2, batch_size=8, num_threads=1, warmup_epochs=1), name="tiny")
    d = tmp_path_factory.mktemp("k2")
    train_arrays(arr, arr, params, d, seed=0, progress=False, gate_mc_samples=8)
    return d


def _ranges(i=0):
    return room_ranges(room_poses(3, 42))[i]


def test_mode_fields_follow_the_formula(k2_run):
    pred = Predictor.load(k2_run, mc_samples=16, seed=3)
    assert pred.modes == 2
    out = pred.predict(None, _ranges())
    assert isinstance(out, Prediction) and len(out.modes) == 2
    ref = Predictor.load(k2_run, mc_samples=16, seed=3)
    masks = draw_masks(ref.model, 16, 1, torch.Generator().manual_seed(3))
    o = sample_cached(ref.model, None, scan_tensor(torch.from_numpy(_ranges()[None]), LIDAR.range_min_m,
                                                   LIDAR.range_max_m), masks)
    m = mc_mixture_moments(*o)
    s2 = ref.normalizer.scale ** 2
    for k, mode in enumerate(out.modes):
        np.testing.assert_allclose(mode.pose[:2], ref.normalizer.denormalize(m["p_star"][0, k].numpy()), rtol=1e-9)
        assert mode.u_p == pytest.approx(float(m["u_p"][0, k]) * s2, rel=1e-9)
        assert mode.u_p_epistemic + mode.u_p_aleatoric == pytest.approx(mode.u_p, rel=1e-12)
        assert mode.u_q == pytest.approx(float(m["u_q"][0, k]), rel=1e-9) and mode.heading_var_rad2 == mode.u_q
        assert mode.weight == pytest.approx(float(m["weight"][0, k]), rel=1e-9)
    assert sum(md.weight for md in out.modes) == pytest.approx(1.0)
    top = int(np.argmax(out.weights))
    assert out.top_mode == top and out.u_p == out.modes[top].u_p
    np.testing.assert_array_equal(out.pose, out.modes[top].pose)
    gate = Gate.load(k2_run, 90)
    assert gate.weight_floor == pytest.approx(0.1)
    assert all(out.modes[k].weight >= 0.1 for k in gate.accepted_modes(out))


def test_nan_weights_and_a_nan_mode_pass_through(k2_run):
    pred = Predictor.load(k2_run, mc_samples=4)
    with torch.no_grad():
        pred.model.weight_head[-1].bias[0] = float("nan")
    p = pred.predict(None, _ranges())  # no exception
    assert np.all(np.isnan(p.weights)) and np.all(np.isfinite(p.pose)) and p.top_mode == 0
    assert not Gate(np.inf, np.inf, 100, 0.1).accept(p)  # a NaN weight is never accepted
    pred = Predictor.load(k2_run, mc_samples=4)
    with torch.no_grad():
        pred.model.pos_head[-1].bias[0] = float("nan")  # x of mode 0
    p = pred.predict(None, _ranges())
    assert np.isnan(p.modes[0].pose[0]) and p.top_mode == 1 and np.all(np.isfinite(p.pose))
    with torch.no_grad():
        pred.model.pos_head[-1].bias[3] = float("nan")  # x of mode 1: no finite mode left
    with pytest.raises(InputError, match="non-finite pose"):
        pred.predict(None, _ranges())


def _with_config_modes(src, dst, k):
    shutil.copytree(src, dst)
    cfg = yaml.safe_load((dst / "config.yaml").read_text())
    cfg["model"]["modes"] = k
    (dst / "config.yaml").write_text(yaml.safe_dump(cfg))
    return dst


def test_k_mismatch_names_the_file_and_both_k(k2_run, tmp_path):
    from hybridloc.apps.demo import shipped_model
    from hybridloc.net.checkpoint import load_checkpoint

    d = _with_config_modes(k2_run, tmp_path / "k2-as-k1", 1)
    with pytest.raises(CheckpointError, match=r"best\.pt: checkpoint has K = 2 .* asks for K = 1"):
        Predictor.load(d)
    d = _with_config_modes(shipped_model(), tmp_path / "k1-as-k4", 4)
    with pytest.raises(CheckpointError, match=r"k1-as-k4/best\.pt: checkpoint has K = 1 .* asks for K = 4"):
        Predictor.load(d)
    ck = load_checkpoint(k2_run / "best.pt")
    params = Predictor.load(k2_run).params
    k3 = dataclasses.replace(params, model=dataclasses.replace(params.model, modes=3))
    with pytest.raises(CheckpointError, match=r"mem: checkpoint has K = 2 .* asks for K = 3"):
        Predictor.from_checkpoint(ck, where="mem", params=k3)


def test_resume_with_another_k_is_refused(k2_run, tmp_path):
    from hybridloc.net.params import replace_model

    d = tmp_path / "run"
    shutil.copytree(k2_run, d)
    params = Predictor.load(d).params
    poses = room_poses(8, 1)
    arr = FrameArrays(None, room_ranges(poses), poses, np.zeros(8, dtype=np.int64), ["room"], LIDAR, None)
    with pytest.raises(CheckpointError, match="K = 3 mixture modes, the run's config.yaml has K = 2"):
        train_arrays(arr, arr, replace_model(params, modes=3), d, resume=True, progress=False)
