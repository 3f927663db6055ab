"""`hybridloc simulate` end to end: the small preset, frames agree with the sensors, same seed same bytes,
a killed run leaves nothing valid, bad arguments give one error line."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from hybridloc.cli.main import main
from hybridloc.errors import SequenceError
from hybridloc.formats.sequence import Dataset, read_sequence
from hybridloc.geometry import compose, relative
from hybridloc.sensors import CameraSpec, LidarSpec
from hybridloc.sim.recorder import SimParams, preset_plan, simulate_dataset, trees_equal

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    out = tmp_path_factory.mktemp("sim") / "restaurant_small"
    rc = main(["simulate", "--world", "restaurant", "--preset", "small", "--seed", "0", "--out", str(out), "--quiet"])
    return out, rc


def test_small_preset_runs_and_reads_back(small):
    out, rc = small  # (its run time is a benchmark figure: `hybridloc simulate ... --preset small`, see the report)
    assert rc == 0
    ds = Dataset(out)
    assert [len(ds.split_names(s)) for s in ("train", "val", "test")] == [4, 1, 1]
    assert [ds.num_frames(s) for s in ("train", "val", "test")] == [200, 50, 50]
    assert (out / "trajectories.png").stat().st_size > 10_000 and (out / "samples.png").stat().st_size > 10_000
    seq = ds.sequences("train")[0]
    assert seq.map_path == (out / "map" / "restaurant.yaml").resolve() and seq.map_path.is_file()
    assert seq.meta["world"] == "restaurant" and seq.meta["pattern"] == "loop"
    assert seq.lidar.num_beams == 1150 and seq.lidar.range_max_m == 12.0 and seq.lidar.rate_hz == 8.0
    assert seq.camera.width_px == 320 and seq.camera.height_px == 240
    np.testing.assert_allclose(np.diff(seq.times), 1 / 8)
    from hybridloc.grid import load_map

    grid = load_map(seq.map_path)
    assert grid.is_free(seq.gt[:, :2]).all()
    for fr in (seq[0], seq[len(seq) // 2], seq[-1]):
        assert fr.image.shape == (240, 320, 3) and fr.image.dtype == np.uint8
        assert fr.scan.ranges.shape == (1150,)
        ref = grid.raycast_poses(compose(fr.gt, np.array(seq.lidar.mount_pose))[None], seq.lidar.angles, 12.0)[0]
        ok = fr.scan.valid & (ref < 12.0)
        sig = 0.01 + 0.005 * ref[ok]
        # within 4 sigma except random readings and people (who only shorten ranges)
        close = np.abs(fr.scan.ranges[ok] - ref[ok]) < 4 * sig
        shorter = fr.scan.ranges[ok] < ref[ok]
        assert close.mean() > 0.9 and (close | shorter).mean() > 0.99
    # odometry starts at the origin and its increments follow the ground-truth increments
    np.testing.assert_array_equal(seq.odom[0], [0, 0, 0])
    inc_gt = relative(seq.gt[:-1], seq.gt[1:])
    inc_od = relative(seq.odom[:-1], seq.odom[1:])
    assert np.abs(inc_od[:, :2] - inc_gt[:, :2]).max() < 0.05
    assert np.abs(np.hypot(*inc_od[:, :2].T) - np.hypot(*inc_gt[:, :2].T)).mean() < 0.01


def test_same_seed_same_bytes(tmp_path):
    par = SimParams(camera=CameraSpec(width_px=80, height_px=60))
    a = simulate_dataset("hotel", "small", 7, tmp_path / "a", par, progress=False, only=1)[0]
    b = simulate_dataset("hotel", "small", 7, tmp_path / "b", par, progress=False, only=1)[0]
    c = simulate_dataset("hotel", "small", 8, tmp_path / "c", par, progress=False, only=1)[0]
    assert trees_equal(a, b)
    assert not trees_equal(a, c)
    assert (a / "hotel_train_000" / "images.npy").read_bytes() != (c / "hotel_train_000" / "images.npy").read_bytes()


def test_paper_preset_matches_table_1():
    for world, frames, seqs in [("restaurant", (7848, 2294, 3184), (24, 5, 6)),
                                ("office", (12688, 2964, 2794), (68, 16, 16)),
                                ("hotel", (7625, 1258, 1276), (16, 2, 2))]:
        plans = preset_plan(world, "paper")
        for s, f, n in zip(("train", "val", "test"), frames, seqs):
            assert sum(p.n_frames for p in plans if p.split == s) == f
            assert sum(1 for p in plans if p.split == s) == n
        assert {p.pattern for p in plans} == {"loop", "zigzag", "back_and_forth", "rotations"}


def test_killed_simulate_leaves_nothing_valid(tmp_path):
    out = tmp_path / "killed"
    cfg = tmp_path / "sim.yaml"
    cfg.write_text("lidar: {num_beams: 90, angle_increment_rad: 0.06981317007977318}\n")
    proc = subprocess.Popen([sys.executable, "-m", "hybridloc", "simulate", "--world", "restaurant", "--preset",
                             "paper", "--out", str(out), "--quiet", "--image-size", "32x24", "--no-plots",
                             "--params", str(cfg)], cwd=ROOT,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.time() + 120
        done = []
        while time.time() < deadline and not done:
            time.sleep(0.2)
            done = [p for p in tmp_path.glob(".killed.*.partial/*/sequence.yaml")]
        assert done, "no sequence finished within 120 s"
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    assert not out.exists()
    with pytest.raises(SequenceError):
        Dataset(out)
    # even a sequence that was complete inside the unfinished dataset is refused
    with pytest.raises(SequenceError, match="unfinished"):
        read_sequence(done[0].parent)


@pytest.mark.parametrize("argv, msg", [
    (["--world", "moon"], "unknown world 'moon'"),
    (["--world", "restaurant", "--preset", "huge"], "unknown preset"),
    (["--world", "restaurant", "--image-size", "320by240"], "--image-size"),
    (["--world", "/nonexistent/map.yaml"], "not found"),
])
def test_bad_arguments_give_one_line(tmp_path, capsys, argv, msg):
    rc = main(["simulate", *argv, "--out", str(tmp_path / "o"), "--quiet"])
    err = capsys.readouterr().err.strip()
    assert rc == 1
    assert len(err.splitlines()) == 1 and msg in err and err.startswith("hybridloc simulate: error:")


def test_refuses_to_replace_a_foreign_folder(tmp_path, capsys):
    (tmp_path / "mine.txt").write_text("keep me")
    rc = main(["simulate", "--world", "restaurant", "--out", str(tmp_path), "--quiet", "--sequences", "1"])
    assert rc == 1 and "refusing" in capsys.readouterr().err
    assert (tmp_path / "mine.txt").read_text() == "keep me"


def test_any_map_server_map_can_be_simulated(tmp_path):
    par = SimParams(lidar=LidarSpec(num_beams=180, angle_increment_rad=2 * np.pi / 180),
                    camera=CameraSpec(width_px=64, height_px=48))
    out, plans, world = simulate_dataset(str(ROOT / "maps" / "lab_small.yaml"), "small", 1, tmp_path / "lab", par,
                                         progress=False, only=1)
    seq = Dataset(out).sequences("train")[0]
    assert seq.name == "lab_small_train_000" and len(seq) == 50
    assert seq.ranges.shape == (50, 180) and seq.images.shape == (50, 48, 64, 3)
    assert (out / "map" / "lab_small.appearance.yaml").is_file()
    assert world.appearance.mode == "components"


def test_bad_config_values_give_one_line(tmp_path, capsys):
    cfg = tmp_path / "p.yaml"
    cfg.write_text("lidar_noise: {p_dropout: 2.0}\n")
    rc = main(["simulate", "--world", "restaurant", "--out", str(tmp_path / "o"), "--quiet", "--params", str(cfg)])
    err = capsys.readouterr().err.strip()
    assert rc == 1 and len(err.splitlines()) == 1 and "p_dropout" in err
    cfg.write_text("odometry: {alpha9: 1.0}\n")
    rc = main(["simulate", "--world", "restaurant", "--out", str(tmp_path / "o"), "--quiet", "--params", str(cfg)])
    err = capsys.readouterr().err.strip()
    assert rc == 1 and len(err.splitlines()) == 1 and "alpha9" in err
    assert not (tmp_path / "o").exists()
