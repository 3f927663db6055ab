"""Real-data joins: scan matching, odometry interpolation, dense ground truth, and the import /
relations / map build commands on the vendored Intel sample (and, marked slow, the full data)."""

import math
from pathlib import Path

import numpy as np
import pytest

from hybridloc.cli.main import main
from hybridloc.errors import InputError, LogFormatError
from hybridloc.formats.sequence import read_sequence
from hybridloc.geometry import compose
from hybridloc.realdata import (
    build_intel,
    clean_odometry,
    dense_ground_truth,
    keyframe_holdout_error,
    match_scans,
    odom_at,
)

DATA = Path(__file__).resolve().parent / "data" / "intel"
FULL = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "intel"  # ../shared beside the repo


def test_match_scans(rng):
    raw = np.round(rng.uniform(0.1, 10, (20, 5)), 2).astype(np.float32)
    raw[3, 1] = 81.83
    key = raw[[3, 7, 15]].astype(np.float64) + 0.001  # rounding to 0.01 m absorbs this
    key[0, 1] = np.inf  # "no return" codes compare equal
    np.testing.assert_array_equal(match_scans(key, raw), [3, 7, 15])
    with pytest.raises(LogFormatError, match=r"1 key scan\(s\) match no raw scan \(first: \[1\]\)"):
        match_scans(np.stack([raw[3], raw[3] + 1]), raw)
    dup = np.vstack([raw, raw[7:8]])
    with pytest.raises(LogFormatError, match=r"1 match several \(first: \[0\]\)"):
        match_scans(raw[7:8], dup)


def test_odom_at_interpolates_and_holds_ends():
    t = np.array([0.0, 1.0, 3.0])
    p = np.array([[0.0, 0.0, 3.0], [1.0, 0.0, -3.0], [1.0, 2.0, -3.0]])
    out = odom_at(t, p, [-1.0, 0.5, 2.0, 5.0])
    np.testing.assert_allclose(out, [[0, 0, 3.0], [0.5, 0, math.pi], [1.0, 1.0, -3.0], [1.0, 2.0, -3.0]])
    with pytest.raises(InputError, match="sorted"):
        odom_at(t[::-1], p, [0.5])


def test_clean_odometry_drops_out_of_order_messages():
    # straight drive at 0.03 m per message; message 5 carries the pose of message 0 (stamped late)
    x = 0.03 * np.arange(12)
    x[5] = 0.0
    poses = np.column_stack([x, np.zeros(12), np.zeros(12)])
    t, p = clean_odometry(np.arange(12.0), poses, spike_m=0.1)
    assert t.tolist() == [0, 1, 2, 3, 4, 6, 7, 8, 9, 10, 11]
    np.testing.assert_array_equal(p[:, 0], np.delete(x, 5))
    # a 0.03 m wiggle is below the threshold and stays
    poses[5, 0] = 0.03 * 5 - 0.03
    assert clean_odometry(np.arange(12.0), poses, spike_m=0.1)[0].shape == (12,)


def test_dense_ground_truth_undoes_a_scale_error():
    # The robot drives straight along x at 1 m per scan; odometry under-reads by 10 %. Key frames
    # at scans 0 and 10 are exact. The correction 1 m is distributed by distance: exact everywhere.
    n = 16
    truth = np.column_stack([np.arange(n, dtype=float), np.zeros(n), np.zeros(n)])
    odom = truth * [0.9, 1, 1]
    gt, inside = dense_ground_truth([0, 10], truth[[0, 10]], odom)
    np.testing.assert_allclose(gt[:11], truth[:11], atol=1e-12)
    assert inside[:11].all() and not inside[11:].any()
    # after the last key frame: odometry from it (0.9 m per scan)
    np.testing.assert_allclose(gt[11:, 0], 10 + 0.9 * np.arange(1, 6))


def test_dense_ground_truth_hits_key_frames_and_distributes_a_heading_correction():
    # odometry turns by 0.1 rad in place at scan 0..2 then drives; key frames say the true turn was 0.2.
    odom = np.array([[0, 0, 0], [0, 0, 0.05], [0, 0, 0.1], [1, 0, 0.1]], float)
    odom[3] = compose(odom[2], [1.0, 0, 0])
    keys = np.array([[0.0, 0.0, 0.0], [math.cos(0.2), math.sin(0.2), 0.2]])
    gt, _ = dense_ground_truth([0, 3], keys, odom, rot_weight_m_per_rad=1.0)
    np.testing.assert_allclose(gt[0], keys[0], atol=1e-12)
    np.testing.assert_allclose(gt[3], keys[1], atol=1e-12)
    # motion parameter s: 0, 0.05, 0.1, 1.1 (1 m + 0.1 rad); gt heading in between is
    # odometry heading + s/1.1 of the 0.1 rad correction (D's rotation)
    np.testing.assert_allclose(gt[1, 2], 0.05 + 0.1 * 0.05 / 1.1, atol=1e-12)
    np.testing.assert_allclose(gt[2, 2], 0.1 + 0.1 * 0.1 / 1.1, atol=1e-12)
    with pytest.raises(InputError, match="strictly increasing"):
        dense_ground_truth([3, 0], keys, odom)


def test_build_intel_on_the_real_sample():
    rl = build_intel(DATA / "intel_sample.bag", DATA / "intel_sample.gfs.log")
    assert rl.stamps.shape == (635,) and rl.key_idx.shape == (30,)
    assert rl.key_idx[:3].tolist() == [168, 180, 187]
    # key scans keep their corrected pose exactly, and their ranges are those of the log
    np.testing.assert_allclose(rl.gt[rl.key_idx], rl.key_poses, atol=1e-9)
    from hybridloc.formats.carmen import read_carmen

    arr = read_carmen(DATA / "intel_sample.gfs.log").laser_arrays()
    np.testing.assert_allclose(np.sort(arr["laser_poses"][:, 0]), np.sort(rl.key_poses[:, 0]))
    assert rl.lidar.angle_increment_rad == pytest.approx(math.pi / 180)
    assert rl.meta["bag_angle_increment_rad"] == pytest.approx(math.pi / 179, rel=1e-6)
    h = keyframe_holdout_error(rl.key_idx, rl.key_poses, rl.odom, rl.stamps)
    assert h["n"] == 14 and 0.0 < h["trans_mean_m"] < 0.1


def test_cli_import_relations_and_map_build(tmp_path, capsys):
    rel = DATA / "intel_sample.relations"
    seq = tmp_path / "dense"
    assert main(["import", "--log", str(DATA / "intel_sample.bag"), "--corrected-log",
                 str(DATA / "intel_sample.gfs.log"), "--out", str(seq)]) == 0
    s = read_sequence(seq)
    assert len(s) == 635 and s.gt is not None and s.meta["num_key_frames"] == 30
    capsys.readouterr()
    assert main(["relations", "--trajectory", str(seq), "--relations", str(rel), "--json"]) == 0
    import json

    res = json.loads(capsys.readouterr().out)
    assert res["n"] == 52 and 0.005 < res["trans_mean_m"] < 0.06
    # the same through a TUM file
    from hybridloc.formats.tum import write_tum

    write_tum(tmp_path / "gt.tum", s.times, s.gt)
    assert main(["relations", "--trajectory", str(tmp_path / "gt.tum"), "--relations", str(rel), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["trans_mean_m"] == pytest.approx(res["trans_mean_m"], abs=1e-6)
    out = tmp_path / "m" / "sample.yaml"
    assert main(["map", "build", "--sequence", str(seq), "--resolution", "0.1", "--out", str(out)]) == 0
    from hybridloc.grid import load_map

    g = load_map(out)
    assert g.resolution == 0.1 and g.occupied_mask.sum() > 200 and g.free_mask.sum() > 2000
    # the key scans end on walls of the map they helped build
    k = s.gt[::10]
    r = np.asarray(s.ranges[::10], float)
    ang = k[:, 2:3] + s.lidar.angles[None]
    ok = (r > 0.1) & (r < 20)
    xy = np.stack([k[:, 0:1] + np.cos(ang) * r, k[:, 1:2] + np.sin(ang) * r], -1)[ok]
    assert np.median(g.distance_at(xy)) <= 0.1


def test_cli_import_carmen_and_errors(tmp_path, capsys):
    assert main(["import", "--log", str(DATA / "intel_sample.gfs.log"), "--corrected",
                 "--out", str(tmp_path / "gfs")]) == 0
    s = read_sequence(tmp_path / "gfs")
    assert len(s) == 30 and np.all(np.diff(s.times) >= 0)
    bad = tmp_path / "bad.log"
    bad.write_text("FLASER 2 1.0\n")
    assert main(["import", "--log", str(bad), "--out", str(tmp_path / "x")]) == 1
    assert "bad.log:1: malformed FLASER" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
    assert main(["map", "build", "--sequence", str(tmp_path / "nope"), "--out", str(tmp_path / "m.yaml")]) == 1
    assert main(["relations", "--trajectory", str(tmp_path / "gfs"), "--relations",
                 str(DATA / "intel_sample.relations")]) == 1  # relative stamps: nothing matches
    assert "no relation" in capsys.readouterr().err


@pytest.mark.slow
@pytest.mark.skipif(not FULL.is_dir(), reason="full Intel data not present")
def test_full_intel_facts(tmp_path):
    """The README's measured facts: corrected 0.036 m / 0.56 deg and raw odometry 3.25 m / 17.8 deg on the
    97 relations between corrected scans; raw odometry 7.38 m on all 2,984."""
    from hybridloc.formats.relations import read_relations, relation_error

    rl = build_intel(FULL / "intel.sort.bag", FULL / "intel.gfs.log")
    rel = read_relations(FULL / "intel.relations")
    keys = relation_error(rl.stamps[rl.key_idx], rl.key_poses, rel, tolerance_s=0.001)
    raw = relation_error(rl.stamps[rl.key_idx], rl.odom[rl.key_idx], rel, tolerance_s=0.001)
    allraw = relation_error(rl.stamps, rl.odom, rel, tolerance_s=0.001)
    assert keys.n == raw.n == 97 and allraw.n == 2984
    assert keys.trans_mean_m == pytest.approx(0.036, abs=0.0005) and keys.rot_mean_deg == pytest.approx(0.56, abs=0.01)
    assert raw.trans_mean_m == pytest.approx(3.25, abs=0.005) and raw.rot_mean_deg == pytest.approx(17.8, abs=0.05)
    assert allraw.trans_mean_m == pytest.approx(7.38, abs=0.005)


def test_write_real_dataset_splits_in_time(tmp_path):
    from hybridloc.realdata import write_real_dataset

    rl = build_intel(DATA / "intel_sample.bag", DATA / "intel_sample.gfs.log")
    ds = write_real_dataset(rl, tmp_path / "ds", fractions=(0.5, 0.25, 0.25))
    inside = np.nonzero(rl.gt_inside)[0]  # scans 168 .. 632
    assert inside[0] == 168 and inside[-1] == 632
    seqs = {s: ds.sequences(s)[0] for s in ("train", "val", "test")}
    # 465 frames: cuts at round(232.5) = 232 and round(348.75) = 349
    assert [len(seqs[s]) for s in ("train", "val", "test")] == [232, 117, 116]
    assert seqs["train"].times[-1] < seqs["val"].times[0] <= seqs["val"].times[-1] < seqs["test"].times[0]
    np.testing.assert_allclose(seqs["test"].gt[-1], rl.gt[632])
    with pytest.raises(InputError, match="fractions"):
        write_real_dataset(rl, tmp_path / "x", fractions=(0.5, 0.5, 0.5))


def test_write_real_dataset_renders_images_at_ground_truth(tmp_path):
    from hybridloc.realdata import write_real_dataset
    from hybridloc.sensors import CameraSpec
    from hybridloc.sim.camera import Renderer
    from hybridloc.sim.worlds import load_world

    rl = build_intel(DATA / "intel_sample.bag", DATA / "intel_sample.gfs.log")
    rl.gt_inside[:] = False
    rl.gt_inside[200:230] = True  # 30 frames are enough
    # a map of this sample, built from its own ground truth
    from hybridloc.mapping import MapBuildParams, build_map

    m = build_map(rl.gt[rl.gt_inside], rl.ranges[rl.gt_inside], rl.lidar, MapBuildParams(resolution_m=0.1))
    m.save(tmp_path / "m.yaml")
    cam = CameraSpec(width_px=32, height_px=24)
    ds = write_real_dataset(rl, tmp_path / "ds", map_yaml=tmp_path / "m.yaml", camera=cam, render_seed=3)
    train = ds.sequences("train")[0]
    assert train.images.shape == (18, 24, 32, 3) and train.camera.width_px == 32
    # the image of a frame is the render at its ground-truth pose (same world, no noise: close)
    ref = Renderer(load_world(str(tmp_path / "m.yaml"), seed=3), cam)
    from hybridloc.sim.camera import random_lighting

    light = random_lighting(np.random.default_rng(3))
    clean = ref.render(train.gt[0], light)
    got = np.asarray(train.images[0], int)
    assert np.abs(clean.astype(int) - got).mean() < 6.0  # pixel noise sigma 3
    turned = ref.render(train.gt[0] + [0.0, 0.0, 1.5], light)  # looking elsewhere: clearly different
    assert np.abs(turned.astype(int) - got).mean() > 2 * np.abs(clean.astype(int) - got).mean()
    with pytest.raises(InputError, match="needs map_yaml"):
        write_real_dataset(rl, tmp_path / "x", camera=cam)
