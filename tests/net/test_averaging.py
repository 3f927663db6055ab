"""The weight average of ``train.ema_epochs``: the update rule on literal values, and what training ships."""

import pytest
import torch

from hybridloc.errors import ConfigError
from hybridloc.net.averaging import WeightAverage, ema_decay
from hybridloc.net.params import TrainParams
from hybridloc.net.train import train_arrays


def test_decay_is_one_over_the_horizon_in_steps():
    assert ema_decay(1.0, 100) == pytest.approx(0.99)
    assert ema_decay(2.0, 50) == pytest.approx(0.99)
    assert ema_decay(0.5, 1) == 0.0  # a horizon below one step: the last weights
    with pytest.raises(ValueError):
        ema_decay(0.0, 10)
    with pytest.raises(ConfigError, match="ema_epochs"):
        TrainParams(ema_epochs=-1)


def test_average_follows_the_rule_with_its_warm_start():
    """w_avg <- d w_avg + (1 - d) w, d = min(decay, (t + 1) / (t + 10)): 0.1 at the first update, 2/11 at the
    second; integer buffers are copied."""
    net = torch.nn.Sequential(torch.nn.Linear(1, 1, bias=False), torch.nn.BatchNorm1d(1))
    with torch.no_grad():
        net[0].weight.fill_(1.0)
    avg = WeightAverage(net, decay=0.9)
    with torch.no_grad():
        net[0].weight.fill_(3.0)
        net[1].num_batches_tracked.fill_(7)
    avg.update(net)
    assert float(avg.module[0].weight) == pytest.approx(0.1 * 1.0 + 0.9 * 3.0)  # 2.8
    assert int(avg.module[1].num_batches_tracked) == 7
    with torch.no_grad():
        net[0].weight.fill_(0.0)
    avg.update(net)
    d = 2 / 11
    assert float(avg.module[0].weight) == pytest.approx(d * 2.8)
    assert float(net[0].weight.detach()) == 0.0 and not avg.module[0].weight.requires_grad
    for _ in range(200):
        avg.update(net)
    assert avg.updates == 202 and abs(float(avg.module[0].weight)) < 2.8 * 0.9 ** 150


def test_training_ships_the_average_and_resumes_it(tiny_params, room_arrays, tmp_path):
    """best.pt / last.pt hold the averaged weights (what was validated); last.pt also the optimizer's own; a
    resumed run ends where an uninterrupted one does."""
    arr = room_arrays(16, images=False)
    p3 = tiny_params("scan", epochs=3, ema_epochs=1.0)
    full = train_arrays(arr, arr, p3, tmp_path / "full", seed=3, progress=False, fit_gate=False)
    ck = torch.load(tmp_path / "full" / "last.pt", weights_only=True)
    w_avg, w_raw = ck["state_dict"], ck["train_state_dict"]
    assert ck["average_updates"] == 3 * (16 // 8)
    assert any(not torch.equal(w_avg[k], w_raw[k]) for k in w_avg if w_avg[k].dtype.is_floating_point)
    off = train_arrays(arr, arr, tiny_params("scan", epochs=3), tmp_path / "off", seed=3, progress=False,
                       fit_gate=False)
    ck_off = torch.load(tmp_path / "off" / "last.pt", weights_only=True)
    assert "train_state_dict" not in ck_off
    for k in w_raw:  # the average never feeds back into the optimizer's walk
        assert torch.equal(w_raw[k], ck_off["state_dict"][k]), k
    assert [h["train_loss"] for h in off["history"]] == [h["train_loss"] for h in full["history"]]
    assert [h["val_loss"] for h in off["history"]] != [h["val_loss"] for h in full["history"]]
    cut = train_arrays(arr, arr, tiny_params("scan", epochs=3, ema_epochs=1.0, time_budget_min=1e-9),
                       tmp_path / "cut", seed=3, progress=False, fit_gate=False)  # stops after the first epoch
    assert cut["epochs_run"] == 1
    res = train_arrays(arr, arr, p3, tmp_path / "cut", seed=3, resume=True, progress=False, fit_gate=False)
    ck_cut = torch.load(tmp_path / "cut" / "last.pt", weights_only=True)
    assert [h["epoch"] for h in res["history"]] == [0, 1, 2] and ck_cut["average_updates"] == ck["average_updates"]
    for k in w_avg:
        torch.testing.assert_close(ck_cut["state_dict"][k], w_avg[k], rtol=0, atol=1e-6)
