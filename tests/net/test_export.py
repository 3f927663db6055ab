"""ONNX export: onnxruntime's samples equal torch's for the same dropout masks (K = 1 and K = 3)."""

import numpy as np
import pytest
import torch

onnxruntime = pytest.importorskip("onnxruntime")

from hybridloc.net.export import example_inputs, export_onnx  # noqa: E402
from hybridloc.net.mc_dropout import mc_moments, sample_cached  # noqa: E402
from hybridloc.net.predictor import Predictor  # noqa: E402


@pytest.fixture(scope="module")
def shipped_run():
    from hybridloc.apps.demo import shipped_model

    return shipped_model()


def test_onnx_matches_torch_for_same_masks(tmp_path, shipped_run):
    """K = 1 (the shipped run): the four outputs of before, equal to torch for the same masks."""
    out = export_onnx(shipped_run, tmp_path / "model.onnx")
    pred = Predictor.load(shipped_run, mc_samples=8)
    sess = onnxruntime.InferenceSession(str(out), providers=["CPUExecutionProvider"])
    for n, t in ((1, 32), (1, 8)):  # dynamic T
        ins = example_inputs(pred, n=n, t=t, generator=torch.Generator().manual_seed(n))
        *x, masks = ins
        img = x[0] if pred.model.image_encoder is not None else None
        scan = x[-1] if pred.model.scan_encoder is not None else None
        ref = sample_cached(pred.model, img, scan, masks)
        feed = {i.name: v.numpy() for i, v in zip(sess.get_inputs(), ins)}
        got = sess.run(["p", "s_p", "q", "s_q"], feed)
        for g, r in zip(got, ref):
            np.testing.assert_allclose(g, r.numpy(), rtol=1e-4, atol=1e-5)
        m_onnx = mc_moments(*(torch.from_numpy(g) for g in got))
        m_ref = mc_moments(*ref)
        np.testing.assert_allclose(m_onnx["u_p"].numpy(), m_ref["u_p"].numpy(), rtol=1e-3, atol=1e-7)
    # different masks give different samples: the heads really are stochastic in the exported graph
    ins = example_inputs(pred, n=1, t=2)
    feed = {i.name: v.numpy() for i, v in zip(sess.get_inputs(), ins)}
    p = sess.run(["p"], feed)[0]
    assert not np.allclose(p[0], p[1])
    meta = {x.key: x.value for x in __import__("onnx").load(str(out)).metadata_props}
    assert float(meta["position_scale"]) == pytest.approx(pred.normalizer.scale) and meta["modes"] == "1"
    assert [o.name for o in sess.get_outputs()] == ["p", "s_p", "q", "s_q"]


def test_onnx_keeps_every_mode_of_a_mixture(tmp_path, tiny_params, room_arrays):
    """K = 3 fusion run: the graph has a fifth output (logits) and every output keeps the mode dim; onnxruntime
    equals torch for the same masks (rtol 1e-4), and so do the per-mode moments and weights."""
    import dataclasses

    from hybridloc.net.mc_dropout import mc_mixture_moments
    from hybridloc.net.train import train_arrays

    params = tiny_params("fusion", epochs=1)
    params = dataclasses.replace(params, model=dataclasses.replace(params.model, modes=3))
    arr = room_arrays(16)
    run = tmp_path / "run"
    train_arrays(arr, arr, params, run, seed=0, progress=False, gate_mc_samples=4)
    out = export_onnx(run, tmp_path / "k3.onnx")
    pred = Predictor.load(run, mc_samples=4)
    sess = onnxruntime.InferenceSession(str(out), providers=["CPUExecutionProvider"])
    names = [o.name for o in sess.get_outputs()]
    assert names == ["p", "s_p", "q", "s_q", "logits"]
    for t in (16, 5):
        ins = example_inputs(pred, n=1, t=t, generator=torch.Generator().manual_seed(t))
        ref = sample_cached(pred.model, ins[0], ins[1], ins[2])
        got = sess.run(names, {i.name: v.numpy() for i, v in zip(sess.get_inputs(), ins)})
        assert got[0].shape == (t, 1, 3, 2) and got[4].shape == (t, 1, 3)
        for g, r in zip(got, ref):
            np.testing.assert_allclose(g, r.numpy(), rtol=1e-4, atol=1e-5)
        m_onnx = mc_mixture_moments(*(torch.from_numpy(g) for g in got))
        m_ref = mc_mixture_moments(*ref)
        for k in ("p_star", "u_p", "u_q", "weight"):
            np.testing.assert_allclose(m_onnx[k].numpy(), m_ref[k].numpy(), rtol=1e-3, atol=1e-6)
    meta = {x.key: x.value for x in __import__("onnx").load(str(out)).metadata_props}
    assert meta["modes"] == "3"


def test_onnx_keeps_the_log_range_and_zero_padding(tmp_path, tiny_params, room_arrays):
    """A scan network with ``scan_range: log`` on a 180° laser (``scan_wrap: auto`` -> zeros): onnxruntime
    equals torch for the same masks."""
    import dataclasses

    from hybridloc.net.train import train_arrays

    params = tiny_params("scan", epochs=1)
    params = dataclasses.replace(params, model=dataclasses.replace(params.model, scan_range="log", scan_wrap="auto"))
    arr = room_arrays(16, images=False)
    half = dataclasses.replace(arr.lidar, num_beams=arr.lidar.num_beams // 2)
    arr = dataclasses.replace(arr, ranges=np.ascontiguousarray(arr.ranges[:, :half.num_beams]), lidar=half)
    run = tmp_path / "run"
    train_arrays(arr, arr, params, run, seed=0, progress=False, gate_mc_samples=2)
    out = export_onnx(run, tmp_path / "log.onnx")
    pred = Predictor.load(run, mc_samples=4)
    assert pred.params.model.scan_wrap == "zeros" and pred.params.model.scan_range == "log"
    sess = onnxruntime.InferenceSession(str(out), providers=["CPUExecutionProvider"])
    ins = example_inputs(pred, n=1, t=6, generator=torch.Generator().manual_seed(3))
    ref = sample_cached(pred.model, None, ins[0], ins[1])
    got = sess.run(["p", "s_p", "q", "s_q"], {i.name: v.numpy() for i, v in zip(sess.get_inputs(), ins)})
    for g, r in zip(got, ref):
        np.testing.assert_allclose(g, r.numpy(), rtol=1e-4, atol=1e-5)
