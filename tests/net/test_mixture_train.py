"""Training a mixture head (issue 16): a toy bimodal target is fitted by two modes with weights near ½, the
collapse measures land in train_log.csv, and the mode means start at the K-means centres of the training
positions (the collapse guard)."""

import csv
import math

import numpy as np
import pytest
from netroom import LIDAR, room_ranges

from hybridloc.errors import InputError
from hybridloc.net import Predictor
from hybridloc.net.data import FrameArrays
from hybridloc.net.mixture import kmeans_centres, mode_spread, usage_entropy_np, weight_entropy
from hybridloc.net.params import ModelParams, NetParams, TrainParams
from hybridloc.net.train import build_model, init_mode_means, train_arrays

A, B = np.array([1.0, 1.0]), np.array([5.0, 3.0])


def _bimodal(n=64, seed=0):
    """One place's scans (a fixed pose, range noise only) labelled with pose A for half the frames and B for
    the other half: the input cannot tell them apart, so the answer is "A or B, half and half"."""
    g = np.random.default_rng(seed)
    scan_pose = np.array([[3.0, 2.0, 0.3]])
    ranges = np.repeat(room_ranges(scan_pose), n, axis=0) + g.normal(0, 0.01, (n, LIDAR.num_beams)).astype(np.float32)
    poses = np.zeros((n, 3))
    poses[:, :2] = np.where((np.arange(n) % 2 == 0)[:, None], A, B) + g.normal(0, 0.05, (n, 2))
    return FrameArrays(None, ranges.astype(np.float32), poses, np.zeros(n, dtype=np.int64), ["toy"], LIDAR, None)


def _params(**train_kw):
    tk = dict(epochs=25, batch_size=16, lr=5e-3, warmup_epochs=3, num_threads=1, scan_noise_m=0.0,
              beam_drop_max=0.0)
    tk.update(train_kw)
    return NetParams(model=ModelParams(mode="scan", scan_channels=(4, 8), scan_kernel=3, token_dim=16,
                                       attention_heads=2, dropout_p=0.1, head_hidden=(16,), modes=2),
                     train=TrainParams(**tk), name="toy")


SEED = 4  # a seed on which the mixture NLL collapses without the guard (seeds 0-7 collapse: 4 of 8 with neither
# the mode-mean start nor the guard, 6 of 8 with the start alone, 0 of 8 with both: docs/network_modes.md)


def test_two_modes_fit_a_bimodal_target(tmp_path):
    """Measured: modes within 0.05 m of A and B, weights 0.55 / 0.45, about 2 s."""
    arr = _bimodal()
    res = train_arrays(arr, arr, _params(), tmp_path / "run", seed=SEED, progress=False, gate_mc_samples=8)
    pred = Predictor.load(tmp_path / "run", mc_samples=8)
    p = pred.predict(None, arr.ranges[0])
    means = np.array([m.pose[:2] for m in p.modes])
    d = np.hypot(*(means[:, None] - np.stack([A, B])[None]).transpose(2, 0, 1))  # mode x place
    assert d.min(0).max() < 0.5, means  # each place has a mode near it
    assert sorted(d.argmin(1)) == [0, 1], means  # and the two modes are at different places
    assert all(0.3 <= m.weight <= 0.7 for m in p.modes), p.weights
    last = res["history"][-1]
    assert last["val_best_of_k_err_m"] < 0.5 < 1.5 < last["val_pos_err_m"]  # the top mode is wrong half the time
    assert last["val_mode_spread_m"] == pytest.approx(np.hypot(*(A - B)), abs=0.5)
    assert last["val_usage_entropy"] > 0.6 and last["val_weight_entropy"] > 0.5  # ln 2 = 0.69
    rows = list(csv.DictReader((tmp_path / "run" / "train_log.csv").open()))
    assert len(rows) == 25
    for col in ("val_best_of_k_err_m", "val_weight_entropy", "val_usage_entropy", "val_mode_spread_m"):
        assert float(rows[-1][col]) == pytest.approx(last[col])


def test_without_the_guard_the_same_seed_collapses(tmp_path):
    """The guard earns its place: with mode_wta_weight = 0 the same training ends with one heavy mode between
    the places (measured: weights 0.97 / 0.03, best-of-2 error 1.2 m, spread 2.2 m, entropy of the mean
    weights 0.14 nats). The numbers come from a chaotic training; the bounds leave room."""
    arr = _bimodal()
    res = train_arrays(arr, arr, _params(mode_wta_weight=0.0), tmp_path / "run", seed=SEED, progress=False,
                       fit_gate=False)
    last = res["history"][-1]
    assert last["val_usage_entropy"] < 0.4 and last["val_best_of_k_err_m"] > 0.6 and last["val_mode_spread_m"] < 3.5


def test_k1_log_has_the_mixture_columns_at_their_single_mode_values(tiny_params, room_arrays, tmp_path):
    arr = room_arrays(16, images=False)
    res = train_arrays(arr, arr, tiny_params("scan", epochs=1), tmp_path / "r", seed=0, progress=False,
                       fit_gate=False)
    row = res["history"][0]
    assert row["val_best_of_k_err_m"] == row["val_pos_err_m"]
    assert row["val_weight_entropy"] == row["val_usage_entropy"] == row["val_mode_spread_m"] == 0.0


def test_mode_means_start_at_kmeans_centres():
    arr = _bimodal()
    from hybridloc.net.data import PoseNormalizer

    norm = PoseNormalizer.fit(arr.poses)
    model = build_model(_params(), seed=0)
    centres = init_mode_means(model, arr.poses, norm)
    order = np.argsort(centres[:, 0])
    np.testing.assert_allclose(centres[order], np.stack([A, B]), atol=0.05)
    bias = model.pos_head[-1].bias.detach().numpy().reshape(2, 3)[:, :2]
    np.testing.assert_allclose(norm.denormalize(bias), centres, atol=1e-5)
    k1 = build_model(NetParams(model=ModelParams(mode="scan", scan_channels=(4,), token_dim=8, attention_heads=2)), 0)
    before = {k: v.clone() for k, v in k1.state_dict().items()}
    assert init_mode_means(k1, arr.poses, norm).shape == (0, 2)
    assert all((before[k] == v).all() for k, v in k1.state_dict().items())  # K = 1: untouched


def test_kmeans_centres_spread_over_clusters():
    g = np.random.default_rng(1)
    blobs = np.array([[0.0, 0.0], [10.0, 0.0], [0.0, 10.0], [10.0, 10.0]])
    pts = np.concatenate([b + g.normal(0, 0.3, (50, 2)) for b in blobs])
    c = kmeans_centres(pts, 4)
    assert np.hypot(*(c[:, None] - blobs[None]).transpose(2, 0, 1)).min(0).max() < 0.2
    np.testing.assert_array_equal(c, kmeans_centres(pts, 4))  # no random draw
    assert kmeans_centres(np.ones((3, 2)), 2).tolist() == [[1.0, 1.0], [1.0, 1.0]]  # fewer distinct points than K
    with pytest.raises(InputError, match="kmeans_centres"):
        kmeans_centres(np.zeros((0, 2)), 2)


def test_entropy_and_spread_measures():
    w = np.array([[0.5, 0.5], [1.0, 0.0], [0.9, 0.1]])
    np.testing.assert_allclose(weight_entropy(w), [math.log(2), 0.0, -(0.9 * math.log(0.9) + 0.1 * math.log(0.1))])
    assert str(weight_entropy(w[1:2])[0]) == "0.0"
    assert usage_entropy_np(np.array([[1.0, 0.0], [0.0, 1.0]])) == pytest.approx(math.log(2))
    means = np.array([[[0.0, 0.0], [3.0, 4.0], [0.0, 0.0]]])  # pairwise 5, 0, 5
    np.testing.assert_allclose(mode_spread(means), [10.0 / 3.0])
    assert mode_spread(np.zeros((2, 1, 2))).tolist() == [0.0, 0.0]
