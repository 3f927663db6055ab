import numpy as np
import pytest
import torch
import yaml
from netroom import CAMERA, LIDAR, room_images, room_poses, room_ranges

from hybridloc.errors import CheckpointError, InputError
from hybridloc.net import Prediction, Predictor
from hybridloc.net.data import FrameArrays, image_tensor, resize_images, scan_tensor
from hybridloc.net.mc_dropout import draw_masks, mc_moments, sample_cached
from hybridloc.net.params import ModelParams, NetParams, TrainParams
from hybridloc.net.train import train_arrays


def _params(mode):
    return NetParams(model=ModelParams(mode=mode, image_width_px=16, image_height_px=16, image_channels=(4, 8),
                                       scan_channels=(4, 8), scan_kernel=3, token_dim=16, attention_heads=2,
                                       dropout_p=0.25, head_hidden=(16,)),
                     train=TrainParams(epochs=1, batch_size=8, num_threads=1), name="tiny")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {}
    poses = room_poses(24, 0)
    for mode in ("fusion", "scan"):
        imgs = resize_images(room_images(poses), 16, 16) if mode == "fusion" else None
        arr = FrameArrays(imgs, room_ranges(poses), poses, np.zeros(24, dtype=np.int64), ["room"], LIDAR,
                          CAMERA if mode == "fusion" else None)
        d = tmp_path_factory.mktemp(mode)
        train_arrays(arr, arr, _params(mode), d, seed=0, progress=False, gate_mc_samples=8)
        out[mode] = d
    return out


def _frame(i=0):
    p = room_poses(3, 42)
    return room_images(p)[i], room_ranges(p)[i], p


def test_prediction_units_follow_the_formula_and_scale(runs):
    pred = Predictor.load(runs["fusion"], mc_samples=16, seed=3)
    img, rng, _ = _frame()
    out = pred.predict(img, rng)
    assert isinstance(out, Prediction) and out.pose.shape == (3,) and -np.pi < out.pose[2] <= np.pi
    # recompute by hand with the same masks: u_p (m²) = u_p (normalized) · scale²
    ref = Predictor.load(runs["fusion"], mc_samples=16, seed=3)
    g = torch.Generator().manual_seed(3)
    model = ref.model
    masks = draw_masks(model, 16, 1, g)
    o = sample_cached(model, image_tensor(torch.from_numpy(resize_images(img[None], 16, 16))),
                      scan_tensor(torch.from_numpy(rng[None]), LIDAR.range_min_m, LIDAR.range_max_m), masks)
    m = mc_moments(*o)
    s2 = ref.normalizer.scale ** 2
    assert out.u_p == pytest.approx(float(m["u_p"][0]) * s2, rel=1e-9)
    assert out.u_p_epistemic + out.u_p_aleatoric == pytest.approx(out.u_p, rel=1e-12)
    assert out.u_q == pytest.approx(float(m["u_q"][0]), rel=1e-9)
    assert out.heading_var_rad2 == out.u_q
    xy = ref.normalizer.denormalize(m["p_star"].numpy())[0]
    np.testing.assert_allclose(out.pose[:2], xy, rtol=1e-9)
    q = m["q_star"].numpy()[0]
    assert out.pose[2] == pytest.approx(np.arctan2(q[1], q[0]))


def test_seeded_and_batch_equals_single(runs):
    img, rng, p = _frame()
    a = Predictor.load(runs["fusion"], mc_samples=8, seed=1).predict(img, rng)
    b = Predictor.load(runs["fusion"], mc_samples=8, seed=1).predict(img, rng)
    c = Predictor.load(runs["fusion"], mc_samples=8, seed=2).predict(img, rng)
    np.testing.assert_array_equal(a.pose, b.pose)
    assert a.u_p == b.u_p and a.u_p != c.u_p
    batch = Predictor.load(runs["fusion"], mc_samples=8).predict_batch(room_images(p), room_ranges(p))
    assert len(batch) == 3 and all(isinstance(x, Prediction) for x in batch)


def test_nan_ranges_are_no_return(runs):
    pred = Predictor.load(runs["fusion"], mc_samples=4, seed=0)
    img, rng, _ = _frame()
    r_nan = rng.copy()
    r_nan[::3] = np.nan
    r_zero = rng.copy()
    r_zero[::3] = 0.0  # <= range_min: also no return, so the same network input
    a = pred.predict(img, r_nan)
    pred2 = Predictor.load(runs["fusion"], mc_samples=4, seed=0)
    b = pred2.predict(img, r_zero)
    assert np.all(np.isfinite(a.pose)) and np.isfinite(a.u_p)
    np.testing.assert_allclose(a.pose, b.pose)


@pytest.mark.parametrize("bad, match", [
    (lambda img, r: (img.astype(np.float32), r), "uint8"),
    (lambda img, r: (img[:, :-1], r), "shape"),
    (lambda img, r: (img[..., :2], r), "shape"),
    (lambda img, r: (None, r), "needs an image"),
    (lambda img, r: (img, r[:-1]), "64 beams"),
    (lambda img, r: (img, r.astype(str)), "numbers"),
])
def test_bad_input_is_input_error(runs, bad, match):
    pred = Predictor.load(runs["fusion"], mc_samples=4)
    img, rng, _ = _frame()
    with pytest.raises(InputError, match=match):
        pred.predict(*bad(img, rng))


def test_scan_only_model(runs):
    pred = Predictor.load(runs["scan"], mc_samples=4)
    assert pred.mode == "scan" and pred.camera is None
    img, rng, _ = _frame()
    a = pred.predict(None, rng)
    assert np.all(np.isfinite(a.pose))
    with pytest.raises(InputError, match="no valid return"):
        pred.predict(None, np.full(LIDAR.num_beams, np.nan, dtype=np.float32))


def test_checkpoint_of_another_config_is_refused(runs, tmp_path):
    import shutil

    bad = tmp_path / "mixed"
    shutil.copytree(runs["fusion"], bad)
    (bad / "best.pt").unlink()
    shutil.copy(runs["scan"] / "best.pt", bad / "best.pt")
    with pytest.raises(CheckpointError, match="another model configuration"):
        Predictor.load(bad)
    # a config edited to another architecture with the same mode
    cfg = yaml.safe_load((runs["fusion"] / "config.yaml").read_text())
    cfg["model"]["token_dim"] = 32
    (bad / "config.yaml").write_text(yaml.safe_dump(cfg))
    shutil.copy(runs["fusion"] / "best.pt", bad / "best.pt")
    with pytest.raises(CheckpointError, match="another model configuration"):
        Predictor.load(bad)
    (bad / "best.pt").write_bytes(b"not a checkpoint")
    (bad / "config.yaml").write_text((runs["fusion"] / "config.yaml").read_text())
    with pytest.raises(CheckpointError, match="cannot read"):
        Predictor.load(bad)
    with pytest.raises(CheckpointError, match="no config.yaml"):
        Predictor.load(tmp_path / "nothing")
