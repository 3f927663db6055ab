"""The scan encoder's two input options: padding at the scan's ends (``model.scan_wrap``) and the range
channel (``model.scan_range``); their defaults keep every earlier checkpoint's hash."""

import dataclasses
import math

import numpy as np
import pytest
import torch
import yaml

from hybridloc.errors import ConfigError
from hybridloc.net.model import FusionLocNet
from hybridloc.net.params import ModelParams, params_hash
from hybridloc.net.train import fit_scan_wrap
from hybridloc.sensors import LidarSpec

BASE = ModelParams(mode="scan", scan_channels=(4,), scan_kernel=3, token_dim=8, attention_heads=2, head_hidden=(8,))
LIDAR_180 = LidarSpec(num_beams=180, angle_min_rad=-math.pi / 2, angle_increment_rad=math.radians(1.0),
                      range_min_m=0.1, range_max_m=80.0)


def _first_conv_output(mp, scan):
    torch.manual_seed(0)
    net = FusionLocNet(mp).eval()
    seen = {}
    net.scan_encoder.cnn[0][0].register_forward_hook(lambda m, inp, out: seen.update(x=inp[0], y=out))
    with torch.no_grad():
        net(None, scan)
    return seen["x"], seen["y"]


def test_zero_padding_keeps_the_first_beam_apart_from_the_last():
    """Kernel 3, stride 2: output 0 reads beams -1, 0, 1. With 'circular' beam -1 is the last beam, so changing
    the last beam changes output 0; with 'zeros' it does not (and the other outputs agree between the two)."""
    scan = torch.rand(1, 2, 16, generator=torch.Generator().manual_seed(1))
    other = scan.clone()
    other[0, :, -1] += 0.5
    for wrap, moves in (("circular", True), ("zeros", False)):
        mp = dataclasses.replace(BASE, scan_wrap=wrap)
        y0 = _first_conv_output(mp, scan)[1]
        y1 = _first_conv_output(mp, other)[1]
        assert bool((y0[..., 0] != y1[..., 0]).any()) is moves, wrap
        torch.testing.assert_close(y0[..., 1:7], y1[..., 1:7])  # outputs 1..6 read beams 1..13 only
    yc = _first_conv_output(dataclasses.replace(BASE, scan_wrap="circular"), scan)[1]
    yz = _first_conv_output(dataclasses.replace(BASE, scan_wrap="zeros"), scan)[1]
    torch.testing.assert_close(yc[..., 1:], yz[..., 1:])
    assert not torch.allclose(yc[..., 0], yz[..., 0])


def test_log_range_channel_by_hand():
    """'log': channel 0 becomes log(1 + 32 x) / log(1 + 32): 0 -> 0, 1/32 -> log 2 / log 33, 1 -> 1; the valid
    channel is untouched. 'linear' feeds the input as it is."""
    x = torch.tensor([[[0.0, 1 / 32, 0.5, 1.0], [0.0, 1.0, 1.0, 1.0]]])
    seen_lin = _first_conv_output(BASE, x)[0]
    torch.testing.assert_close(seen_lin, x)
    seen_log = _first_conv_output(dataclasses.replace(BASE, scan_range="log"), x)[0]
    expect = torch.tensor([[[0.0, math.log(2) / math.log(33), math.log(17) / math.log(33), 1.0],
                            [0.0, 1.0, 1.0, 1.0]]])
    torch.testing.assert_close(seen_log, expect)


def test_defaults_keep_old_hashes_and_options_change_them():
    """The shipped run's config.yaml predates both fields: it reads them at their defaults and its checkpoint's
    hash still matches; either option changes the hash."""
    from hybridloc.net.checkpoint import load_checkpoint, read_run_config
    from hybridloc.resources import resource_path

    run = resource_path("models", "restaurant_small")
    assert "scan_wrap" not in (run / "config.yaml").read_text()
    mp = read_run_config(run).model
    assert (mp.scan_wrap, mp.scan_range) == ("circular", "linear")
    assert params_hash(mp) == load_checkpoint(run / "best.pt")["model_hash"]
    for kw in ({"scan_wrap": "zeros"}, {"scan_range": "log"}):
        assert params_hash(dataclasses.replace(mp, **kw)) != params_hash(mp)
    hashes = {params_hash(dataclasses.replace(BASE, scan_wrap=w, scan_range=r))
              for w in ("circular", "zeros") for r in ("linear", "log")}
    assert len(hashes) == 4
    for kw, match in (({"scan_wrap": "wrap"}, "scan_wrap"), ({"scan_range": "sqrt"}, "scan_range")):
        with pytest.raises(ConfigError, match=match):
            ModelParams(**kw)
    with pytest.raises(ConfigError, match="auto"):
        FusionLocNet(dataclasses.replace(BASE, scan_wrap="auto"))


def test_auto_wrap_is_resolved_from_the_lidar_and_written_into_the_run(tmp_path, tiny_params, room_arrays):
    from hybridloc.net.params import NetParams
    from hybridloc.net.train import train_arrays

    p = NetParams(model=dataclasses.replace(BASE, scan_wrap="auto"))
    assert fit_scan_wrap(p, LIDAR_180).model.scan_wrap == "zeros"
    assert fit_scan_wrap(p, LidarSpec()).model.scan_wrap == "circular"  # the 360° RPLiDAR default
    fixed = NetParams(model=dataclasses.replace(BASE, scan_wrap="zeros"))
    assert fit_scan_wrap(fixed, LidarSpec()).model.scan_wrap == "zeros"  # an explicit choice is kept

    params = tiny_params("scan", epochs=1)
    params = dataclasses.replace(params, model=dataclasses.replace(params.model, scan_wrap="auto"))
    arr = room_arrays(16, images=False)  # the room's 360° LiDAR
    half = dataclasses.replace(arr.lidar, num_beams=arr.lidar.num_beams // 2)  # its front half: 180°
    arr_half = dataclasses.replace(arr, ranges=np.ascontiguousarray(arr.ranges[:, :half.num_beams]), lidar=half)
    for a, wrap in ((arr, "circular"), (arr_half, "zeros")):
        run = tmp_path / wrap
        train_arrays(a, a, params, run, seed=0, progress=False, gate_mc_samples=2)
        assert yaml.safe_load((run / "config.yaml").read_text())["model"]["scan_wrap"] == wrap
        from hybridloc.net.predictor import Predictor

        pred = Predictor.load(run, mc_samples=2)
        assert pred.params.model.scan_wrap == wrap
        conv = pred.model.scan_encoder.cnn[0][0]
        assert conv.padding_mode == wrap
        assert np.all(np.isfinite(pred.predict_arrays(None, a.ranges[:2])["u_p"]))
