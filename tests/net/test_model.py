import dataclasses

import pytest
import torch

from hybridloc.errors import ConfigError
from hybridloc.net.model import FusionLocNet, resnet34_trunk
from hybridloc.net.params import ModelParams
from hybridloc.schema import load_config


def test_resnet34_trunk_has_the_reference_parameter_count():
    # torchvision resnet34: 21,797,672 parameters, of which the 1000-way fc holds 512·1000 + 1000
    trunk, c = resnet34_trunk()
    assert c == 512
    assert sum(p.numel() for p in trunk.parameters()) == 21_797_672 - 513_000


def test_faithful_and_small_configs_build_and_run():
    for name in ("small", "faithful"):
        p = load_config(f"configs/net/{name}.yaml").net
        mp = dataclasses.replace(p.model, image_width_px=64, image_height_px=48)  # keep the test quick
        m = FusionLocNet(mp).eval()
        with torch.no_grad():
            o = m(torch.zeros(2, 3, 48, 64), torch.zeros(2, 2, 1150))
        assert o.p.shape == (2, 2) and o.q.shape == (2, 2) and o.s_p.shape == (2,) and o.s_q.shape == (2,)
    small = load_config("configs/net/small.yaml").net
    n = sum(t.numel() for t in FusionLocNet(small.model).parameters())
    assert n * 4 < 5e6  # the demo checkpoint stays under ~5 MB


def test_log_variance_is_clamped():
    mp = ModelParams(mode="scan", scan_channels=(4,), token_dim=8, attention_heads=2, head_hidden=(8,))
    m = FusionLocNet(mp).eval()
    with torch.no_grad():
        m.pos_head[-1].bias[2] = 1e3
        m.ori_head[-1].bias[2] = -1e3
        o = m(None, torch.zeros(1, 2, 64))
    assert float(o.s_p) == mp.log_var_max and float(o.s_q) == mp.log_var_min


@pytest.mark.parametrize("kw, match", [({"mode": "both"}, "mode"), ({"dropout_p": 0.0}, "dropout_p"),
                                       ({"token_dim": 10, "attention_heads": 4}, "divisible"),
                                       ({"scan_kernel": 4}, "odd")])
def test_bad_model_params(kw, match):
    with pytest.raises(ConfigError, match=match):
        ModelParams(**kw)


def test_scan_pool_averages_groups_of_beams_and_keeps_old_hashes():
    """scan_pool=k feeds the scan CNN the mean of each group of k beams (both channels); the default 1
    leaves the architecture hash of earlier checkpoints unchanged."""
    from hybridloc.net.params import params_hash

    base = ModelParams(mode="scan", scan_channels=(4,), scan_kernel=3, token_dim=8, attention_heads=2)
    pooled = dataclasses.replace(base, scan_pool=4)
    assert params_hash(base) == params_hash(dataclasses.replace(base, scan_pool=1))
    assert params_hash(pooled) != params_hash(base)
    torch.manual_seed(0)
    net = FusionLocNet(pooled).eval()
    seen = {}
    net.scan_encoder.cnn.register_forward_hook(lambda m, inp, out: seen.update(x=inp[0]))
    scan = torch.arange(2 * 16, dtype=torch.float32).reshape(1, 2, 16)
    net(None, scan)
    expect = torch.tensor([[[1.5, 5.5, 9.5, 13.5], [17.5, 21.5, 25.5, 29.5]]])
    assert torch.equal(seen["x"], expect)
    with pytest.raises(ConfigError, match="scan_pool"):
        ModelParams(scan_pool=0)
