import math

import numpy as np
import pytest
import torch

from hybridloc.net.data import image_tensor, scan_tensor
from hybridloc.net.mc_dropout import draw_masks, mc_dropout_mode, mc_moments, sample_cached, sample_naive
from hybridloc.net.model import FusionLocNet, MaskedDropout
from hybridloc.net.train import build_model


def test_moments_equal_paper_formula_on_literal_samples():
    # T = 2, N = 1
    p_t = torch.tensor([[[0.0, 0.0]], [[2.0, 4.0]]])
    s_p = torch.tensor([[0.0], [math.log(3.0)]])
    q_t = torch.tensor([[[1.0, 0.0]], [[0.0, 1.0]]])
    s_q = torch.tensor([[math.log(0.1)], [math.log(0.3)]])
    m = mc_moments(p_t, s_p, q_t, s_q)
    # p* = (1, 2); paper: 1/T Σ [p_t² − p*²] = ((0 + 4)/2 − 1) + ((0 + 16)/2 − 4) = 1 + 4 = 5; mean σ² = (1 + 3)/2
    np.testing.assert_allclose(m["p_star"].numpy(), [[1.0, 2.0]])
    assert float(m["u_p_epistemic"][0]) == pytest.approx(5.0)
    assert float(m["u_p_aleatoric"][0]) == pytest.approx(2.0)
    assert float(m["u_p"][0]) == pytest.approx(7.0)
    # q* = (0.5, 0.5); epistemic 0.25 + 0.25; aleatoric (0.1 + 0.3)/2
    np.testing.assert_allclose(m["q_star"].numpy(), [[0.5, 0.5]])
    assert float(m["u_q_epistemic"][0]) == pytest.approx(0.5)
    assert float(m["u_q_aleatoric"][0]) == pytest.approx(0.2)
    assert float(m["u_q"][0]) == pytest.approx(0.7)


def test_moments_never_negative_for_identical_samples():
    p = torch.full((32, 3, 2), 1e4, dtype=torch.float32) + 1e-3
    m = mc_moments(p, torch.full((32, 3), -10.0), p, torch.full((32, 3), -10.0))
    assert torch.all(m["u_p_epistemic"] >= 0)
    np.testing.assert_allclose(m["u_p"].numpy(), math.exp(-10.0), rtol=1e-6)


def _model_and_inputs(tiny_params, room_arrays, mode="fusion"):
    params = tiny_params(mode)
    model = build_model(params, seed=3)
    # non-trivial BatchNorm running statistics so that train-mode BN would give different numbers
    g = torch.Generator().manual_seed(0)
    for m in model.modules():
        if isinstance(m, torch.nn.modules.batchnorm._BatchNorm):
            m.running_mean.copy_(torch.randn(m.running_mean.shape, generator=g) * 0.3)
            m.running_var.copy_(torch.rand(m.running_var.shape, generator=g) + 0.5)
    arr = room_arrays(6, seed=1)
    img = image_tensor(torch.from_numpy(arr.images)) if mode != "scan" else None
    scan = scan_tensor(torch.from_numpy(arr.ranges), arr.lidar.range_min_m, arr.lidar.range_max_m)
    return model, img, scan


@pytest.mark.parametrize("mode", ["fusion", "scan", "image"])
def test_cached_encoder_equals_t_full_passes_with_same_masks(tiny_params, room_arrays, mode):
    model, img, scan = _model_and_inputs(tiny_params, room_arrays, mode)
    masks = draw_masks(model, 8, scan.shape[0], torch.Generator().manual_seed(7))
    cached = sample_cached(model, img, scan, masks)
    naive = sample_naive(model, img, scan, masks)
    for a, b in zip(cached, naive):
        assert a.shape == b.shape and a.shape[:2] == (8, 6)
        torch.testing.assert_close(a, b, rtol=1e-5, atol=1e-6)


def test_masks_differ_across_samples_and_outputs_vary(tiny_params, room_arrays):
    model, img, scan = _model_and_inputs(tiny_params, room_arrays)
    masks = draw_masks(model, 4, scan.shape[0], torch.Generator().manual_seed(1))
    for t in range(1, 4):
        assert not torch.equal(masks[0], masks[t])
    keep = float(masks.mean())
    assert abs(keep - (1 - model.params.dropout_p)) < 0.05
    out = sample_cached(model, img, scan, masks)
    assert float((out.p[0] - out.p[1]).abs().max()) > 1e-4
    # same generator seed -> same masks (seedable)
    again = draw_masks(model, 4, scan.shape[0], torch.Generator().manual_seed(1))
    assert torch.equal(masks, again)


def test_batchnorm_stays_in_eval_and_modes_are_restored(tiny_params, room_arrays):
    model, img, scan = _model_and_inputs(tiny_params, room_arrays)
    seen = {}

    def hook(mod, inp, out):
        seen.setdefault(type(mod).__name__, set()).add(mod.training)

    handles = [m.register_forward_hook(hook) for m in model.modules()
               if isinstance(m, (torch.nn.modules.batchnorm._BatchNorm, MaskedDropout))]
    model.train()
    before = {n: m.training for n, m in model.named_modules()}
    with mc_dropout_mode(model):
        model(img, scan)
        assert model.dropout.training is True
    for h in handles:
        h.remove()
    assert seen["BatchNorm2d"] == {False} and seen["BatchNorm1d"] == {False}
    assert seen["MaskedDropout"] == {True}
    assert {n: m.training for n, m in model.named_modules()} == before
    # an exception inside the block restores as well
    model.eval()
    with pytest.raises(RuntimeError), mc_dropout_mode(model):
        raise RuntimeError("boom")
    assert not any(m.training for m in model.modules())


def test_sampling_without_masks_in_mc_mode_is_stochastic(tiny_params, room_arrays):
    model, img, scan = _model_and_inputs(tiny_params, room_arrays)
    with torch.no_grad(), mc_dropout_mode(model):
        a, b = model(img, scan), model(img, scan)
    assert not torch.equal(a.p, b.p)
    model.eval()
    with torch.no_grad():
        c, d = model(img, scan), model(img, scan)
    assert torch.equal(c.p, d.p)
    assert isinstance(model, FusionLocNet)
