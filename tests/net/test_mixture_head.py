"""The mixture-density head of FusionLocNet (model.modes = K): output slots, what K = 1 keeps, the mode-mean
start, and per-mode MC-dropout moments (literal samples; cached == naive sampling)."""

import dataclasses
import math

import numpy as np
import pytest
import torch

from hybridloc.errors import ConfigError, InputError
from hybridloc.net.data import image_tensor, scan_tensor
from hybridloc.net.mc_dropout import as_mixture, draw_masks, mc_mixture_moments, mc_moments, sample_cached, sample_naive
from hybridloc.net.model import FusionLocNet, MixtureOutput, NetOutput
from hybridloc.net.params import ModelParams, params_hash
from hybridloc.net.train import build_model

TINY = ModelParams(mode="scan", scan_channels=(4,), scan_kernel=3, token_dim=8, attention_heads=2, head_hidden=(8,))


def test_k1_keeps_modules_and_keys_and_k_adds_a_weight_branch():
    one = FusionLocNet(TINY)
    assert not hasattr(one, "weight_head")
    k4 = FusionLocNet(dataclasses.replace(TINY, modes=4))
    extra = set(k4.state_dict()) - set(one.state_dict())
    assert extra and all(k.startswith("weight_head.") for k in extra)
    assert k4.pos_head[-1].out_features == 12 and k4.ori_head[-1].out_features == 12
    assert k4.weight_head[-1].out_features == 4
    assert params_hash(TINY) == params_hash(dataclasses.replace(TINY, modes=1))
    assert params_hash(dataclasses.replace(TINY, modes=4)) != params_hash(TINY)
    for bad in (0, 17, 2.0, True):
        with pytest.raises(ConfigError, match="modes"):
            ModelParams(modes=bad)


def test_mixture_output_slots_follow_the_head_layout():
    """Mode k is outputs 3k..3k+2 of each branch; s is clamped per mode; logits have shape (N, K)."""
    mp = dataclasses.replace(TINY, modes=3)
    m = FusionLocNet(mp).eval()
    z = torch.randn(5, m.z_dim, generator=torch.Generator().manual_seed(0))
    with torch.no_grad():
        m.pos_head[-1].bias[5] = 1e3  # s_p of mode 1
        o = m.heads(z)
        raw = m.pos_head(z).view(5, 3, 3)
    assert isinstance(o, MixtureOutput)
    assert o.p.shape == (5, 3, 2) and o.s_p.shape == (5, 3) and o.q.shape == (5, 3, 2) and o.logits.shape == (5, 3)
    torch.testing.assert_close(o.p, raw[..., :2])
    assert torch.all(o.s_p[:, 1] == mp.log_var_max)
    lead = m.heads(z.expand(2, 5, -1))  # leading dims kept: (T, N, K, ...)
    assert lead.p.shape == (2, 5, 3, 2) and lead.logits.shape == (2, 5, 3)
    with pytest.raises(InputError, match="z expected"):
        m.heads(torch.zeros(5, m.z_dim + 1))


def test_set_mode_means_starts_each_mode_at_its_centre():
    m = FusionLocNet(dataclasses.replace(TINY, modes=2)).eval()
    with torch.no_grad():
        for layer in (m.pos_head[-1],):
            layer.weight.zero_()
    m.set_mode_means(torch.tensor([[-1.0, 0.5], [2.0, -0.25]]))
    with torch.no_grad():
        o = m(None, torch.zeros(3, 2, 64))
    torch.testing.assert_close(o.p, torch.tensor([[-1.0, 0.5], [2.0, -0.25]]).expand(3, 2, 2))
    with pytest.raises(InputError, match="centres expected"):
        m.set_mode_means(torch.zeros(3, 2))
    with pytest.raises(InputError, match="one mode"):
        FusionLocNet(TINY).set_mode_means(torch.zeros(1, 2))


def test_mixture_moments_on_literal_samples():
    """T = 2, N = 1, K = 2: each slot's moments are the paper's formula on that slot alone; the weight is the
    mean over samples of the softmax weights."""
    p_t = torch.tensor([[[[0.0, 0.0], [5.0, 5.0]]], [[[2.0, 4.0], [5.0, 5.0]]]])  # (2, 1, 2, 2)
    s_p = torch.tensor([[[0.0, -1.0]], [[math.log(3.0), -1.0]]])
    q_t = torch.tensor([[[[1.0, 0.0], [0.0, 1.0]]], [[[0.0, 1.0], [0.0, 1.0]]]])
    s_q = torch.tensor([[[math.log(0.1), 0.0]], [[math.log(0.3), 0.0]]])
    logits = torch.tensor([[[0.0, 0.0]], [[0.0, math.log(3.0)]]])  # softmax (½, ½), (¼, ¾)
    m = mc_mixture_moments(p_t, s_p, q_t, s_q, logits)
    # slot 0 = tests/net/test_mc_dropout.py's literal case: p* (1, 2), u_p = 5 + 2, u_q = 0.5 + 0.2
    np.testing.assert_allclose(m["p_star"][0].numpy(), [[1.0, 2.0], [5.0, 5.0]])
    np.testing.assert_allclose(m["u_p_epistemic"][0].numpy(), [5.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(m["u_p_aleatoric"][0].numpy(), [2.0, math.exp(-1.0)], rtol=1e-6)
    np.testing.assert_allclose(m["u_q"][0].numpy(), [0.7, 1.0], rtol=1e-6)
    np.testing.assert_allclose(m["weight"][0].numpy(), [0.375, 0.625], rtol=1e-7)  # float32 ln 3
    assert float(m["weight"].sum()) == pytest.approx(1.0)
    one = mc_moments(p_t[:, :, 0], s_p[:, :, 0], q_t[:, :, 0], s_q[:, :, 0])
    for k, v in one.items():
        torch.testing.assert_close(m[k][:, 0], v)
    nan = mc_mixture_moments(p_t, s_p, q_t, s_q, torch.full_like(logits, float("nan")))
    assert torch.all(torch.isnan(nan["weight"]))  # passed through, not raised
    with pytest.raises(InputError, match="logits_t"):
        mc_mixture_moments(p_t, s_p, q_t, s_q, logits[..., :1])


def test_as_mixture_of_a_single_output():
    o = NetOutput(torch.ones(3, 4, 2), torch.zeros(3, 4), torch.ones(3, 4, 2), torch.zeros(3, 4))
    mx = as_mixture(o)
    assert mx.p.shape == (3, 4, 1, 2) and mx.logits.shape == (3, 4, 1)
    m = mc_mixture_moments(*mx)
    assert torch.all(m["weight"] == 1.0)
    torch.testing.assert_close(m["u_p"][:, 0], mc_moments(*o)["u_p"])


@pytest.mark.parametrize("mode", ["fusion", "scan"])
def test_cached_equals_naive_sampling_for_k3(tiny_params, room_arrays, mode):
    params = tiny_params(mode)
    params = dataclasses.replace(params, model=dataclasses.replace(params.model, modes=3))
    model = build_model(params, seed=2)
    arr = room_arrays(5, seed=4)
    img = image_tensor(torch.from_numpy(arr.images)) if mode != "scan" else None
    scan = scan_tensor(torch.from_numpy(arr.ranges), arr.lidar.range_min_m, arr.lidar.range_max_m)
    masks = draw_masks(model, 6, 5, torch.Generator().manual_seed(9))
    cached, naive = sample_cached(model, img, scan, masks), sample_naive(model, img, scan, masks)
    assert isinstance(cached, MixtureOutput) and isinstance(naive, MixtureOutput)
    for a, b in zip(cached, naive):
        assert a.shape == b.shape and a.shape[:3] == (6, 5, 3)
        torch.testing.assert_close(a, b, rtol=1e-5, atol=1e-6)
    assert float((cached.p[0] - cached.p[1]).abs().max()) > 1e-5  # samples differ: dropout acts on every slot
    with pytest.raises(InputError, match="masks expected"):
        sample_cached(model, img, scan, masks[0])


def test_small_k4_config_is_small_with_four_modes():
    from hybridloc.schema import load_config

    small, k4 = load_config("configs/net/small.yaml").net, load_config("configs/net/small_k4.yaml").net
    assert k4.model == dataclasses.replace(small.model, modes=4)
    assert k4.train == dataclasses.replace(small.train, mode_wta_weight=1.0, mode_entropy_weight=0.0, epochs=80,
                                           time_budget_min=19.0)
    m = FusionLocNet(dataclasses.replace(k4.model, image_width_px=64, image_height_px=48)).eval()
    with torch.no_grad():
        o = m(torch.zeros(2, 3, 48, 64), torch.zeros(2, 2, 1150))
    assert o.p.shape == (2, 4, 2) and o.logits.shape == (2, 4)
    extra = sum(t.numel() for t in m.parameters()) - sum(t.numel() for t in FusionLocNet(small.model).parameters())
    assert 0 < extra < 0.05 * sum(t.numel() for t in m.parameters())  # the heads are a small part of the network
