"""A map the code has never seen, end to end from the map alone: a small building drawn here, a tiny scan
network trained on scans rendered from it (``hybridloc train --map``), and kidnaps on a simulated sequence
in that building recovered by the hybrid localizer."""

import math

import numpy as np
import pytest

from hybridloc.errors import CheckpointError, ConfigError, MapError
from hybridloc.grid import OccupancyGrid
from hybridloc.sensors import LidarSpec

torch = pytest.importorskip("torch")

LIDAR = LidarSpec(num_beams=90, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 90, range_min_m=0.1,
                  range_max_m=10.0)


def building(res=0.05):
    """An 8 m x 6 m floor drawn here: a room at the right behind a 1 m door, a room at the lower left, a table,
    a shelf, a counter and a cabinet, so that no two places look alike."""
    w, h = 8.0, 6.0
    d = np.zeros((int(h / res), int(w / res)), dtype=np.int16)

    def block(x0, y0, x1, y1):
        i0, j0 = int(y0 / res), int(x0 / res)
        return slice(i0, max(i0 + 1, int(y1 / res))), slice(j0, max(j0 + 1, int(x1 / res)))

    def wall(x0, y0, x1, y1):
        d[block(x0, y0, x1, y1)] = 100

    def gap(x0, y0, x1, y1):
        d[block(x0, y0, x1, y1)] = 0

    wall(0, 0, w, 0.1), wall(0, h - 0.1, w, h), wall(0, 0, 0.1, h), wall(w - 0.1, 0, w, h)
    wall(4.5, 0, 4.6, 3.5), gap(4.45, 1.2, 4.65, 2.2)  # the room at the right and its door
    wall(0, 3.5, 3.0, 3.6), gap(1.0, 3.45, 1.9, 3.65)  # the room at the lower left and its door
    wall(1.0, 0.8, 1.8, 1.3), wall(6.0, 1.0, 6.3, 2.6), wall(5.5, 4.5, 7.2, 4.9), wall(2.2, 4.6, 2.6, 5.4)
    return OccupancyGrid(d, res, (0.0, 0.0, 0.0))


def tiny(epochs):
    from hybridloc.net.params import ModelParams, NetParams, TrainParams

    return NetParams(
        model=ModelParams(mode="scan", scan_channels=(16, 32, 32), scan_kernel=5, scan_pool=1, token_dim=32,
                          attention_heads=2, dropout_p=0.2, head_hidden=(32,)),
        train=TrainParams(epochs=epochs, batch_size=64, lr=3e-3, warmup_epochs=2, num_threads=2, map_share=0.5),
        name="tiny-map")


def walk(grid, start, frames, seed):
    """A robot path in the building: forward 5 cm a step, turning away from walls (ground truth (F, 3))."""
    from hybridloc.geometry import compose

    rng = np.random.default_rng(seed)
    pose, out = np.asarray(start, float), []
    turn = 0.0
    for k in range(frames):
        if k % 40 == 0:
            turn = rng.uniform(-0.04, 0.04)
        nxt = compose(pose, np.array([0.05, 0.0, turn]))
        if grid.distance_at(nxt[None, :2])[0] < 0.45:
            nxt = compose(pose, np.array([0.0, 0.0, 0.25]))
        pose = nxt
        out.append(pose.copy())
    return np.array(out)


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    from hybridloc.net.maptrain import train_from_map

    root = tmp_path_factory.mktemp("mapbuild")
    grid = building()
    grid.save(root / "building.yaml")
    res = train_from_map(root / "building.yaml", tiny(16), root / "run", lidar=LIDAR, n_train=6000, n_val=500,
                         seed=0, progress=False)
    return root, grid, res


def test_a_network_trained_from_the_map_alone_finds_the_robot(trained):
    """16 epochs on 6,000 rendered scans (+32 fresh per batch): 44 s of epochs on this 2-core machine alone (4 min while
    a training shared the cores; the epochs are fixed, so the network is the same). Measured: the
    held-out rendered validation error fell from 2.55 m (a mean guess in the 8 x 6 m floor) to 1.32 m, and on
    a simulated recording through the building the median error is 0.86 m. A tiny network from a minute of
    training is a coarse guess; the hybrid's scan-fit check turns it into a recovery (next test)."""
    from hybridloc.net.predictor import Predictor

    root, grid, res = trained  # the training time is a figure, not an assertion (timings on a shared machine vary)
    hist = res["history"]
    assert hist[-1]["val_pos_err_m"] < 0.7 * hist[0]["val_pos_err_m"]
    pred = Predictor.load(root / "run", mc_samples=4, seed=0)
    gt = walk(grid, [1.5, 4.5, 0.0], 300, seed=1)
    ranges = grid.raycast_poses(gt, LIDAR.angles, LIDAR.range_max_m).astype(np.float32)
    ranges += np.random.default_rng(2).normal(0, 0.01, ranges.shape).astype(np.float32)
    a = pred.predict_arrays(None, ranges)
    err = np.hypot(*(a["pose"][:, :2] - gt[:, :2]).T)
    assert np.median(err) < 1.5, np.median(err)


def test_the_hybrid_recovers_from_kidnaps_with_the_map_only_network(trained, tmp_path):
    """Two trials x two kidnaps (each at least 3 m) on recordings simulated in the building: the hybrid with
    the map-only network recovers every kidnap (measured 4/4, median time to recover 0.5 s, no false
    re-initialization); MCL alone none (0/4)."""
    from hybridloc.apps.kidnap import kidnap
    from hybridloc.formats import SequenceWriter
    from hybridloc.formats.sequence import write_dataset_split

    root, grid, _ = trained
    ds = tmp_path / "ds"
    names = []
    for s, start in enumerate(([1.5, 4.5, 0.0], [6.5, 3.0, math.pi])):
        gt = walk(grid, start, 320, seed=10 + s)
        rng = np.random.default_rng(20 + s)
        ranges = grid.raycast_poses(gt, LIDAR.angles, LIDAR.range_max_m) + rng.normal(0, 0.01, (len(gt), 90))
        with SequenceWriter(ds / f"s{s}", LIDAR, None, root / "building.yaml") as w:
            for k in range(len(gt)):
                w.append(k / 8.0, ranges[k].astype(np.float32), gt[k], gt=gt[k])
        names.append(f"s{s}")
    write_dataset_split(ds, test=names)
    rep = kidnap(ds, tmp_path / "rep", model=root / "run", methods=("mcl", "hybrid"), trials=2,
                 kidnaps_per_trial=2, segment_s=12.0, budget_s=8.0, mc_samples=8, seed=3, workers=1,
                 cold_start=False, progress=False)
    hyb, mcl = rep.summary["hybrid"], rep.summary["mcl"]
    assert hyb["kidnaps"] == 4 and hyb["recovered"] >= 3, hyb
    assert hyb["recovered"] > mcl["recovered"]
    assert hyb["false_reinits"] == 0


def test_map_training_refuses_what_it_cannot_do(tmp_path):
    from hybridloc.net.maptrain import train_from_map
    from hybridloc.net.params import ModelParams, NetParams

    grid = building()
    grid.save(tmp_path / "b.yaml")
    with pytest.raises(ConfigError, match="model.mode must be 'scan'"):
        train_from_map(tmp_path / "b.yaml", NetParams(model=ModelParams(mode="fusion")), tmp_path / "r", LIDAR)
    OccupancyGrid(np.full((10, 10), 100, np.int16), 0.05, (0.0, 0.0, 0.0)).save(tmp_path / "w.yaml")
    with pytest.raises(MapError, match=r"w.yaml: no free"):
        train_from_map(tmp_path / "w.yaml", tiny(1), tmp_path / "r2", LIDAR, n_train=64, n_val=8)


def test_fine_tuning_starts_from_the_run_and_checks_it(trained, tmp_path):
    """``init=RUN``: the first epoch starts where the map-only run ended (its validation error on the same frames
    is the run's, not a fresh network's), and a run for another beam count is refused."""
    from hybridloc.net.mapscans import SensorRandomization
    from hybridloc.net.maptrain import map_frames
    from hybridloc.net.train import train_arrays

    root, grid, res = trained
    fr = map_frames(grid, 256, LIDAR, np.random.default_rng(7), SensorRandomization())
    va = map_frames(grid, 128, LIDAR, np.random.default_rng(8), SensorRandomization())
    p = tiny(1)
    import dataclasses

    p = dataclasses.replace(p, train=dataclasses.replace(p.train, lr=1e-5, warmup_epochs=0, map_share=0.0,
                                                         finetune_lr_scale=0.5))
    tuned = train_arrays(fr, va, p, tmp_path / "ft", seed=0, progress=False, init=root / "run", fit_gate=False)
    fresh = train_arrays(fr, va, p, tmp_path / "fresh", seed=0, progress=False, fit_gate=False)
    assert tuned["history"][0]["val_pos_err_m"] < 0.8 * fresh["history"][0]["val_pos_err_m"]
    assert tuned["history"][0]["lr"] == pytest.approx(0.5e-5) and fresh["history"][0]["lr"] == pytest.approx(1e-5)
    with pytest.raises(ConfigError, match="finetune_lr_scale"):
        dataclasses.replace(p.train, finetune_lr_scale=0.0)
    other = LidarSpec(num_beams=45, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 45, range_max_m=10.0)
    fo = map_frames(grid, 128, other, np.random.default_rng(7), SensorRandomization())
    with pytest.raises(CheckpointError, match="trained on 90 beams"):
        train_arrays(fo, None, p, tmp_path / "bad", seed=0, progress=False, init=root / "run", fit_gate=False)


def test_a_fine_tuning_may_not_trade_the_rest_of_the_building_for_the_part_driven(trained, tmp_path):
    """Fine-tuned from the map-only run on frames of the right room alone (a robot that drove only there): the init
    is the first candidate for best.pt, and an epoch replaces it only if it beats it on that room's validation
    frames and keeps the run's rendered validation AURC over the whole floor. Here the plain rule (lowest
    validation AURC) would have kept an epoch the rendered validation refuses, so best.pt is the one the guarded
    rule names from the logged columns (or the init's weights, unchanged)."""
    import dataclasses

    from hybridloc.net.checkpoint import load_checkpoint
    from hybridloc.net.data import PoseNormalizer
    from hybridloc.net.mapscans import SensorRandomization
    from hybridloc.net.maptrain import map_frames, map_validation
    from hybridloc.net.train import build_model, train_arrays
    from hybridloc.net.validation import evaluate_loss

    root, grid, _ = trained

    def right_room(n, seed):
        fr = map_frames(grid, 4 * n, LIDAR, np.random.default_rng(seed), SensorRandomization())
        keep = np.nonzero(fr.poses[:, 0] > 4.7)[0][:n]
        return dataclasses.replace(fr, ranges=fr.ranges[keep], poses=fr.poses[keep], seq=fr.seq[keep])

    fr, va = right_room(512, 11), right_room(128, 12)
    p = tiny(6)
    p = dataclasses.replace(p, train=dataclasses.replace(p.train, lr=3e-3, warmup_epochs=0, map_share=0.25))
    res = train_arrays(fr, va, p, tmp_path / "ft", seed=0, progress=False, init=root / "run", fit_gate=False)
    init = load_checkpoint(root / "run" / "best.pt")
    model = build_model(p, 0)
    model.load_state_dict(init["state_dict"])
    norm = PoseNormalizer.from_dict(init["normalizer"])
    guard = evaluate_loss(model, map_validation(root / "run")[0], norm)["val_aurc_m"]
    crit0 = evaluate_loss(model, va, norm)["val_loss"]  # select_by val_loss in tiny()
    hist = res["history"]
    ok = [r for r in hist if r["val_loss"] < crit0 and r["map_val_aurc_m"] <= guard]
    best = min(ok, key=lambda r: r["val_loss"])["epoch"] if ok else -1
    plain = min(hist, key=lambda r: r["val_loss"])
    assert plain["val_loss"] < crit0 and plain["map_val_aurc_m"] > guard, (crit0, guard, hist)
    assert res["best_epoch"] == best and res["init_kept"] == (best == -1)
    kept = load_checkpoint(tmp_path / "ft" / "best.pt")
    assert kept["epoch"] == best
    if best == -1:
        assert all(torch.equal(kept["state_dict"][k], v) for k, v in init["state_dict"].items())
