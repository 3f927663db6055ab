import json

import numpy as np
import pytest
import torch

from hybridloc.errors import CheckpointError
from hybridloc.net import Gate, Predictor
from hybridloc.net.train import train, train_arrays


def test_tiny_model_overfits_tiny_dataset(tiny_params, room_arrays, tmp_path):
    """32 frames, no augmentation, squared-error loss: it falls by at least 5x in 40 epochs
    (measured 1.19 -> 0.17 with dropout 0.25 still on), the validation position error by 2.5x."""
    params = tiny_params("fusion", epochs=40, warmup_epochs=40, batch_size=8, lr=1e-2, jitter_brightness=0,
                         jitter_contrast=0, jitter_saturation=0, scan_noise_m=0, beam_drop_max=0)
    arr = room_arrays(32, seed=0)
    res = train_arrays(arr, arr, params, tmp_path / "run", seed=0, progress=False, fit_gate=False)
    first, last = res["history"][0]["train_loss"], res["history"][-1]["train_loss"]
    assert last < first / 5, (first, last)
    assert res["history"][-1]["val_pos_err_m"] < res["history"][0]["val_pos_err_m"] / 2.5


def test_training_is_seeded(tiny_params, room_arrays, tmp_path):
    params = tiny_params("scan", epochs=1)
    arr = room_arrays(16, images=False)
    a = train_arrays(arr, arr, params, tmp_path / "a", seed=5, progress=False, fit_gate=False)
    b = train_arrays(arr, arr, params, tmp_path / "b", seed=5, progress=False, fit_gate=False)
    c = train_arrays(arr, arr, params, tmp_path / "c", seed=6, progress=False, fit_gate=False)
    assert a["history"][0]["train_loss"] == b["history"][0]["train_loss"]
    assert a["history"][0]["train_loss"] != c["history"][0]["train_loss"]


def test_train_on_dataset_writes_run_and_resumes(tiny_params, room_dataset, tmp_path):
    data = room_dataset(24)
    out = tmp_path / "run"
    params = tiny_params("fusion", epochs=2)
    res = train(data, params, out, seed=0, progress=False)
    assert res["epochs_run"] == 2
    for f in ("config.yaml", "best.pt", "last.pt", "gate.json", "train_log.csv"):
        assert (out / f).is_file(), f
    assert len((out / "train_log.csv").read_text().strip().splitlines()) == 3
    # checkpoint carries the training normalization
    ck = torch.load(out / "best.pt", weights_only=True)
    assert set(ck["normalizer"]) == {"mean", "scale"} and ck["normalizer"]["scale"] > 0
    assert "optimizer" not in ck
    # resume to 3 epochs continues at epoch index 2
    params3 = tiny_params("fusion", epochs=3)
    res3 = train(data, params3, out, seed=0, resume=True, progress=False)
    assert [h["epoch"] for h in res3["history"]] == [0, 1, 2]
    g = json.loads((out / "gate.json").read_text())
    th = g["thresholds"]
    assert th["100"]["u_p"] is None and th["90"]["u_p"] >= th["80"]["u_p"] >= th["70"]["u_p"] > 0
    assert g["n_frames"] == 24
    # predictions and the gate load back
    pred = Predictor.load(out, mc_samples=8)
    assert pred.lidar.num_beams > 0
    gate = Gate.load(out, 90)
    assert gate.u_p_max == pytest.approx(th["90"]["u_p"])
    # resume with another architecture is refused
    other = tiny_params("scan", epochs=3)
    with pytest.raises(CheckpointError, match="another model configuration"):
        train(data, other, out, seed=0, resume=True, progress=False)


def test_gate_fit_keeps_the_stated_share():
    g = np.random.default_rng(0)
    u_p, u_q = g.exponential(size=1000), g.exponential(size=1000)
    gate = Gate.fit(u_p, u_q, 70)
    assert np.mean(u_p <= gate.u_p_max) == pytest.approx(0.70, abs=0.002)
    both = gate.accept_arrays(u_p, u_q).mean()
    assert 0.40 <= both <= 0.70


def test_rotation_augmentation_is_an_exact_rotation(room_arrays):
    """A circular shift of k beams equals the scan of the robot turned by k·Δ (analytic room)."""
    from netroom import LIDAR, room_ranges

    from hybridloc.net.data import rotate_batch, rotation_ok

    arr = room_arrays(8, seed=3)
    r = torch.from_numpy(arr.ranges)
    q = torch.from_numpy(np.stack([np.cos(arr.poses[:, 2]), np.sin(arr.poses[:, 2])], 1).astype(np.float32))
    img = torch.ones(8, 3, 16, 16)
    g = torch.Generator().manual_seed(0)
    img2, r2, q2 = rotate_batch(img, r, q, 1.0, LIDAR.angle_increment_rad, g)
    th2 = np.arctan2(q2[:, 1].numpy(), q2[:, 0].numpy())
    turned = arr.poses.copy()
    turned[:, 2] = th2
    np.testing.assert_allclose(r2.numpy(), room_ranges(turned), rtol=2e-4, atol=2e-4)
    assert not np.allclose(r2.numpy(), arr.ranges)
    assert torch.all(img2 == 0)
    # share 0 leaves everything alone; the room LiDAR qualifies, an off-centre one does not
    img3, r3, q3 = rotate_batch(img, r, q, 0.0, LIDAR.angle_increment_rad, g)
    assert torch.equal(r3, r) and torch.equal(img3, img)
    from dataclasses import replace

    assert rotation_ok(LIDAR) and not rotation_ok(replace(LIDAR, mount_pose=(0.2, 0.0, 0.0)))


def _room_grid(res=0.05):
    """The synthetic room [0, 6] x [0, 4] as an occupancy grid: a one-cell wall just outside it."""
    from netroom import ROOM

    from hybridloc.grid import OccupancyGrid

    w, h = int(round(ROOM[0] / res)) + 2, int(round(ROOM[1] / res)) + 2
    d = np.zeros((h, w), dtype=np.int16)
    d[0, :] = d[-1, :] = 100
    d[:, 0] = d[:, -1] = 100
    return OccupancyGrid(d, res, (-res, -res, 0.0))


def test_map_rendered_scans_match_the_analytic_room():
    """Rendered scans at the drawn poses equal the analytic box ranges within one cell; the poses are
    in free space at the clearance; occluders only shorten beams; same seed, same batch."""
    from netroom import LIDAR, ROOM, room_ranges

    from hybridloc.net.data import map_scan_batch

    grid = _room_grid()
    poses, r = map_scan_batch(grid, 40, LIDAR, np.random.default_rng(1), clearance_m=0.5, max_people=0)
    assert poses.shape == (40, 3) and r.shape == (40, LIDAR.num_beams) and r.dtype == np.float32
    assert np.all((poses[:, 0] > 0.45) & (poses[:, 0] < ROOM[0] - 0.45))
    assert np.all((poses[:, 1] > 0.45) & (poses[:, 1] < ROOM[1] - 0.45))
    assert np.max(np.abs(r - room_ranges(poses))) <= 0.05 * 1.5
    p2, r2 = map_scan_batch(grid, 40, LIDAR, np.random.default_rng(1), clearance_m=0.5, max_people=0)
    assert np.array_equal(poses, p2) and np.array_equal(r, r2)
    _, rp = map_scan_batch(grid, 40, LIDAR, np.random.default_rng(1), clearance_m=0.5, max_people=3)
    assert np.all(rp <= r + 1e-6)  # people only shorten beams
    short = rp < r - 0.05
    assert short.any() and short.mean() < 0.2
    assert np.all(rp[short] >= 0.5 - 0.25 - 1e-6)  # the near side of a person 0.5..6 m away


def test_map_share_adds_rendered_samples(tiny_params, room_arrays, tmp_path, caplog):
    """Without a map, map_share falls back to off with a warning (same loss as map_share 0); with one,
    training runs, is seeded, and differs from training without it."""
    arr = room_arrays(16, images=False)
    params = tiny_params("scan", epochs=1, map_share=1.0)
    with caplog.at_level("WARNING", logger="hybridloc.net.train"):
        x = train_arrays(arr, arr, params, tmp_path / "x", seed=0, progress=False, fit_gate=False)
    assert "name no map" in caplog.text
    grid = _room_grid()
    a = train_arrays(arr, arr, params, tmp_path / "a", seed=0, progress=False, fit_gate=False, grid=grid)
    b = train_arrays(arr, arr, params, tmp_path / "b", seed=0, progress=False, fit_gate=False, grid=grid)
    c = train_arrays(arr, arr, tiny_params("scan", epochs=1), tmp_path / "c", seed=0, progress=False,
                     fit_gate=False)
    assert a["history"][0]["train_loss"] == b["history"][0]["train_loss"]
    assert a["history"][0]["train_loss"] != c["history"][0]["train_loss"]
    assert x["history"][0]["train_loss"] == c["history"][0]["train_loss"]
    f = train_arrays(room_arrays(16), None, tiny_params("fusion", epochs=1, map_share=0.5), tmp_path / "f",
                     seed=0, progress=False, fit_gate=False, grid=grid)
    assert np.isfinite(f["history"][0]["train_loss"])


def test_scan_pool_is_lowered_for_lasers_with_few_beams(tiny_params):
    """The pool of 4 meant for the 1150-beam RPLiDAR stays for it (1150 // 128 = 8); a 180-beam laser gets 1
    (4 would leave 45 inputs), a 600-beam one 4, a 300-beam one 2."""
    import dataclasses

    from hybridloc.net.train import _fit_scan_pool

    p = tiny_params(mode="scan")
    p4 = dataclasses.replace(p, model=dataclasses.replace(p.model, scan_pool=4))
    assert [_fit_scan_pool(p4, b).model.scan_pool for b in (1150, 600, 300, 180, 90)] == [4, 4, 2, 1, 1]
    assert _fit_scan_pool(p, 180) is p  # nothing to lower: the same parameters
