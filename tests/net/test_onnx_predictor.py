"""The torch-free predictor (hybridloc.net.onnx_predictor): the torch predictor's numbers for the same dropout
masks (K = 1, the shipped run; K = 3, a tiny mixture run), its own seeded masks, the same input checks, clear
errors for missing, old or corrupt files, and a whole hybrid step in a process where torch cannot be imported."""

import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import torch

onnxruntime = pytest.importorskip("onnxruntime")

from netroom import LIDAR, room_images, room_poses, room_ranges  # noqa: E402

from hybridloc.errors import CheckpointError, ConfigError, InputError  # noqa: E402
from hybridloc.net.export import export_onnx  # noqa: E402
from hybridloc.net.inputs import image_array, scan_array  # noqa: E402
from hybridloc.net.mc_dropout import draw_masks  # noqa: E402
from hybridloc.net.onnx_predictor import ONNX_FILE, OnnxPredictor  # noqa: E402
from hybridloc.net.predictor import Predictor  # noqa: E402
from hybridloc.net.runtime import load_predictor  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
FIELDS = ("u_p", "u_q", "u_p_epistemic", "u_p_aleatoric", "u_q_epistemic", "u_q_aleatoric")


@pytest.fixture(scope="module")
def shipped(tmp_path_factory):
    """The shipped run and its export (K = 1, fusion)."""
    from hybridloc.apps.demo import shipped_model

    run = shipped_model()
    path = export_onnx(run, tmp_path_factory.mktemp("onnx") / ONNX_FILE)
    return run, path


@pytest.fixture(scope="module")
def mixture_run(tmp_path_factory):
    """A tiny K = 3 fusion run with model.onnx in its folder."""
    from netroom import CAMERA

    from hybridloc.net.data import FrameArrays, resize_images
    from hybridloc.net.params import ModelParams, NetParams, TrainParams
    from hybridloc.net.train import train_arrays

    params = NetParams(model=ModelParams(mode="fusion", image_width_px=16, image_height_px=16, image_channels=(4, 8),
                                         scan_channels=(4, 8), scan_kernel=3, token_dim=16, attention_heads=2,
                                         dropout_p=0.25, head_hidden=(16,), modes=3),
                       train=TrainParams(epochs=1, batch_size=8, num_threads=1), name="tiny")
    poses = room_poses(16, 0)
    arr = FrameArrays(resize_images(room_images(poses), 16, 16), room_ranges(poses), poses,
                      np.zeros(16, dtype=np.int64), ["room"], LIDAR, CAMERA)
    run = tmp_path_factory.mktemp("k3")
    train_arrays(arr, arr, params, run, seed=0, progress=False, gate_mc_samples=4)
    export_onnx(run, run / ONNX_FILE)
    return run


def _same_masks(torch_pred, onnx_pred, t: int, seed: int):
    """Make both predictors draw the same keep-masks for their next single-frame prediction."""
    masks = draw_masks(torch_pred.model, t, 1, torch.Generator().manual_seed(seed))
    torch_pred.generator = torch.Generator().manual_seed(seed)
    onnx_pred.draw_masks = lambda _t: masks.numpy()


def _frame(camera, lidar, seed=1):
    rng = np.random.default_rng(seed)
    img = rng.integers(0, 255, (camera.height_px, camera.width_px, 3), dtype=np.uint8)
    r = rng.uniform(0.3, 0.9 * lidar.range_max_m, lidar.num_beams).astype(np.float32)
    r[::7] = np.nan  # no returns
    return img, r


def test_inputs_equal_the_torch_conversions():
    from hybridloc.net.data import image_tensor, scan_tensor

    rng = np.random.default_rng(0)
    imgs = rng.integers(0, 255, (2, 6, 5, 3), dtype=np.uint8)
    np.testing.assert_array_equal(image_array(imgs), image_tensor(torch.from_numpy(imgs)).numpy())
    r = rng.uniform(0.0, 14.0, (3, 11)).astype(np.float32)
    r[0, :3] = [np.nan, np.inf, 12.0]  # no return, no return, at range_max: no return
    got = scan_array(r, 0.1, 12.0)
    np.testing.assert_array_equal(got, scan_tensor(torch.from_numpy(r), 0.1, 12.0).numpy())
    assert got.shape == (3, 2, 11) and got.dtype == np.float32 and list(got[0, 1, :3]) == [0.0, 0.0, 0.0]


def test_k1_equals_torch_for_the_same_masks(shipped):
    run, path = shipped
    tp = Predictor.load(run, mc_samples=8)
    op = OnnxPredictor(path, mc_samples=8)
    assert (op.mode, op.modes, op.lidar, op.camera) == (tp.mode, 1, tp.lidar, tp.camera)
    img, r = _frame(tp.camera, tp.lidar)
    for seed in (5, 6):
        _same_masks(tp, op, 8, seed)
        a, b = tp.predict(img, r), op.predict(img, r)
        np.testing.assert_allclose(b.pose, a.pose, rtol=1e-5, atol=1e-5)
        for f in FIELDS:
            np.testing.assert_allclose(getattr(b, f), getattr(a, f), rtol=1e-3, atol=1e-7, err_msg=f)
        assert len(b.modes) == 1 and b.modes[0].weight == 1.0 and b.top_mode == 0


def test_mixture_keeps_every_mode_and_equals_torch(mixture_run):
    tp = Predictor.load(mixture_run, mc_samples=6)
    op = load_predictor(mixture_run, "onnx", mc_samples=6)
    assert isinstance(op, OnnxPredictor) and op.modes == 3
    img, r = room_images(room_poses(1, 9))[0], room_ranges(room_poses(1, 9))[0]
    _same_masks(tp, op, 6, 3)
    a = tp.predict_arrays(img[None], r[None])
    _same_masks(tp, op, 6, 3)
    b = op.predict_arrays(img[None], r[None])
    assert b["mode_pose"].shape == (1, 3, 3) and b["mode_weight"].shape == (1, 3)
    np.testing.assert_allclose(b["mode_pose"], a["mode_pose"], rtol=1e-4, atol=1e-5)
    np.testing.assert_allclose(b["mode_weight"], a["mode_weight"], rtol=1e-4, atol=1e-6)
    np.testing.assert_allclose(b["mode_weight"].sum(1), 1.0)
    for f in FIELDS:
        np.testing.assert_allclose(b[f"mode_{f}"], a[f"mode_{f}"], rtol=1e-3, atol=1e-7, err_msg=f)
    assert b["top_mode"][0] == a["top_mode"][0]


def test_seeded_masks_and_batches(shipped):
    _, path = shipped
    a, b, c = (OnnxPredictor(path, mc_samples=8, seed=s) for s in (0, 0, 1))
    img, r = _frame(a.camera, a.lidar)
    pa, pb, pc = a.predict(img, r), b.predict(img, r), c.predict(img, r)
    np.testing.assert_array_equal(pa.pose, pb.pose)
    assert pa.u_p == pb.u_p and pa.u_p != pc.u_p  # same seed, same masks; another seed, other masks
    d = OnnxPredictor(path, mc_samples=8, seed=0)
    batch = d.predict_batch(np.stack([img, img]), np.stack([r, r]))
    np.testing.assert_array_equal(batch[0].pose, pa.pose)  # frame 0 of a batch draws the first frame's masks
    assert batch[1].u_p != batch[0].u_p  # the second frame draws its own


@pytest.mark.parametrize("bad, match", [
    (lambda img, r: (img.astype(np.float32), r), "uint8"),
    (lambda img, r: (img[:, :-1], r), "shape"),
    (lambda img, r: (None, r), "needs an image"),
    (lambda img, r: (img, r[:-1]), "1150 beams"),
    (lambda img, r: (img, r.astype(str)), "numbers"),
])
def test_bad_input_is_the_torch_predictors_error(shipped, bad, match):
    run, path = shipped
    op, tp = OnnxPredictor(path, mc_samples=2), Predictor.load(run, mc_samples=2)
    img, r = _frame(op.camera, op.lidar)
    for pred in (op, tp):
        with pytest.raises(InputError, match=match):
            pred.predict(*bad(img, r))


def test_missing_old_and_corrupt_files(shipped, tmp_path):
    import onnx

    with pytest.raises(CheckpointError, match="hybridloc export"):
        OnnxPredictor(tmp_path / "none.onnx")
    with pytest.raises(CheckpointError, match=r"no such ONNX model"):
        load_predictor(tmp_path, "onnx")
    bad = tmp_path / "corrupt.onnx"
    bad.write_bytes(b"\x08\x01garbage" * 10)
    with pytest.raises(CheckpointError, match="corrupt.onnx: not a readable ONNX model"):
        OnnxPredictor(bad)
    m = onnx.load(str(shipped[1]))
    keep = [(p.key, p.value) for p in m.metadata_props if p.key not in ("lidar", "camera")]
    del m.metadata_props[:]
    for k, v in keep:
        p = m.metadata_props.add()
        p.key, p.value = k, v
    old = tmp_path / "old.onnx"
    onnx.save(m, str(old))
    with pytest.raises(CheckpointError, match="old.onnx: exported without lidar; re-export"):
        OnnxPredictor(old)
    with pytest.raises(ConfigError, match="torch, onnx"):
        load_predictor(tmp_path, "tensorflow")
    with pytest.raises(InputError, match="mc_samples"):
        OnnxPredictor(shipped[1], mc_samples=0)


def test_a_hybrid_step_without_torch(shipped, tmp_path):
    """In a process where ``import torch`` fails: the ONNX predictor and HybridLocalizer.from_config(runtime='onnx')
    run a step from the shipped run's files (model.onnx beside gate.json) and give a finite pose."""
    import shutil

    run, path = shipped
    folder = tmp_path / "run"
    folder.mkdir()
    shutil.copy(path, folder / ONNX_FILE)
    shutil.copy(Path(run) / "gate.json", folder / "gate.json")
    code = textwrap.dedent(f"""
        import sys
        sys.modules["torch"] = None  # any import of torch now raises ImportError
        import numpy as np
        from hybridloc.hybrid import HybridLocalizer
        loc = HybridLocalizer.from_config({str(ROOT / 'maps' / 'restaurant.yaml')!r}, {str(folder)!r}, runtime="onnx",
                                          mc_samples=8)
        p = loc.predictor
        rng = np.random.default_rng(0)
        img = rng.integers(0, 255, (p.camera.height_px, p.camera.width_px, 3), dtype=np.uint8)
        ranges = rng.uniform(0.5, 8.0, p.lidar.num_beams).astype(np.float32)
        pred = p.predict(img, ranges)
        est = loc.step(img, ranges, np.zeros(3), stamp=0.0)
        print(type(p).__name__, bool(np.all(np.isfinite(pred.pose))), bool(np.all(np.isfinite(est.pose))))
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.split() == ["OnnxPredictor", "True", "True"]
