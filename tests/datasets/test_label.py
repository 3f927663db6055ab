"""``hybridloc label`` (hybridloc.datasets.label): MCL self-labelling of a simulated sequence on maps/lab_small.yaml.

The source: 300 frames along the lab loop (8 cm steps, 0.1 rad turns, so every frame is a filter step),
360-beam scans with 1 cm noise and 2 % dropouts, odometry with 2 % translation noise (tests/mcl/mcl_simhelp.py),
tracked with 500 particles. Measured (seed 0): 280 of 300 frames kept (93.3 %: the 20 settle steps are the only
rejections), label error median 0.017 m, p95 0.027 m, max 0.031 m, heading median 0.25 deg.
"""

import dataclasses
import json
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "mcl"))
from mcl_simhelp import LIDAR, MAP, lab_grid, noisy_odometry, scans, trajectory  # noqa: E402

from hybridloc.cli.main import main  # noqa: E402
from hybridloc.datasets.label import (  # noqa: E402
    REPORT_NAME,
    START_STD,
    LabelCriteria,
    confident,
    default_mcl_params,
    label_sequence,
    parse_frames,
    resolve_frames,
    track,
)
from hybridloc.errors import ConfigError, InputError, MapError  # noqa: E402
from hybridloc.formats.sequence import Dataset, SequenceReader, write_sequence  # noqa: E402
from hybridloc.grid import OccupancyGrid  # noqa: E402
from hybridloc.mcl import MonteCarloLocalizer  # noqa: E402
from hybridloc.sensors import CameraSpec  # noqa: E402

N = 300
PARAMS = dataclasses.replace(default_mcl_params(), n_particles=500)


def _frames(seed: int = 5):
    grid = lab_grid()
    gt = trajectory(step_m=0.08)[:N]
    rng = np.random.default_rng(seed)
    odom = noisy_odometry(gt, rng)
    return 0.1 * np.arange(N), scans(grid, gt, LIDAR, rng), odom, gt


@pytest.fixture(scope="module")
def source(tmp_path_factory):
    """The simulated source sequence (with ground truth) and its arrays (times, ranges, odom, gt)."""
    arrays = _frames()
    path = write_sequence(tmp_path_factory.mktemp("src") / "lab", LIDAR, None, MAP, *arrays)
    return path, arrays


@pytest.fixture(scope="module")
def labelled(source, tmp_path_factory):
    out = tmp_path_factory.mktemp("lab") / "labels"
    return out, label_sequence(source[0], MAP, out, start=source[1][3][0], params=PARAMS, seed=0, progress=False)


def test_labels_from_the_known_start_are_many_and_accurate(labelled):
    out, rep = labelled
    assert rep["frames_selected"] == N and rep["filter_steps"] == N
    assert rep["share_kept"] >= 0.85, rep  # measured 0.933 (280 / 300)
    assert rep["rejected"]["settle"] == 20
    err = rep["label_error"]
    assert err["position_median_m"] < 0.1 and err["position_max_m"] < 0.2, err  # measured 0.017 / 0.031 m
    assert err["heading_median_deg"] < 2.0, err  # measured 0.25 deg
    assert json.loads((out / REPORT_NAME).read_text())["frames_kept"] == rep["frames_kept"]


def test_written_dataset_holds_the_mcl_estimate_not_the_source_gt(source, labelled):
    (src, (times, ranges, odom, gt)), (out, rep) = source, labelled
    ds = Dataset(out)
    assert ds.split_names("train") == ["lab_train"] and ds.split_names("val") == ["lab_val"]
    tr, va = ds.sequences("train")[0], ds.sequences("val")[0]
    n_val = int(round(0.15 * rep["frames_kept"]))
    assert (len(tr), len(va)) == (rep["frames_kept"] - n_val, n_val) == (rep["train_frames"], rep["val_frames"])
    assert tr.times[-1] < va.times[0]  # split in time: val is the last share
    idx = np.array(rep["source_frames"]["train"] + rep["source_frames"]["val"])
    labels = np.concatenate([tr.gt, va.gt])
    np.testing.assert_array_equal(np.concatenate([tr.ranges, va.ranges]), ranges[idx])
    np.testing.assert_array_equal(np.concatenate([tr.odom, va.odom]), odom[idx])
    np.testing.assert_array_equal(np.concatenate([tr.times, va.times]), times[idx])
    assert tr.map_path == MAP.resolve() and tr.lidar == LIDAR
    # the labels are the filter's estimates: the same run again, bit for bit ...
    loc = MonteCarloLocalizer(lab_grid(), PARAMS, np.random.default_rng(0), lidar=LIDAR)
    loc.init_gaussian(gt[0], np.diag(np.square(START_STD)))
    np.testing.assert_array_equal(labels, track(SequenceReader(src), loc, 0, N, progress=False)["pose"][idx])
    # ... and not the source's ground truth (close to it, but not equal)
    d = np.hypot(*(labels[:, :2] - gt[idx, :2]).T)
    assert 0.001 < np.median(d) and d.max() < 0.2, (np.median(d), d.max())


def test_same_seed_same_labels(source, labelled, tmp_path):
    out0, rep0 = labelled
    a = label_sequence(source[0], MAP, tmp_path / "a", start=source[1][3][0], params=PARAMS, seed=0, progress=False)
    label_sequence(source[0], MAP, tmp_path / "b", start=source[1][3][0], params=PARAMS, seed=1, progress=False)
    assert a["source_frames"] == rep0["source_frames"]
    g0 = SequenceReader(out0 / "lab_train").gt
    np.testing.assert_array_equal(SequenceReader(tmp_path / "a" / "lab_train").gt, g0)
    g1 = SequenceReader(tmp_path / "b" / "lab_train").gt
    assert g1.shape != g0.shape or not np.array_equal(g1, g0)


def test_a_start_far_off_gives_no_confident_frame_and_writes_nothing(source, tmp_path):
    """Started 9.5 m off (and turned by 1 rad) the filter is lost from the start: nothing may be labelled."""
    out = tmp_path / "bad"
    with pytest.raises(InputError, match=r"lab: no confident frame") as e:
        label_sequence(source[0], MAP, out, start=np.array([9.5, 1.6, 1.0]), params=PARAMS, progress=False)
    assert str(source[0]) in str(e.value) and "nothing written" in str(e.value)
    assert list(tmp_path.iterdir()) == []  # no OUT, no hidden partial folder
    # why stop_at_lost and clean_start exist: without them the filter re-converges onto a wrong place that
    # passes every per-frame test (measured: 185 frames kept, 5.3 m median error)
    loose = LabelCriteria(stop_at_lost=False, clean_start=False)
    rep = label_sequence(source[0], MAP, out, start=np.array([9.5, 1.6, 1.0]), params=PARAMS, criteria=loose,
                         progress=False)
    assert rep["frames_kept"] > 50 and rep["label_error"]["position_median_m"] > 1.0, rep["label_error"]


def test_confident_criteria_on_literal_tracks():
    """Each criterion on a hand-made 6-frame track (settle 1, fit level -2): which frames pass, what each rejects."""
    cov = np.tile(np.diag([0.01, 0.0001, 0.0004]), (6, 1, 1))  # 0.1 m, 0.01 m, 0.02 rad (1.15 deg)
    cov[3, 0, 0] = 0.2**2  # too wide
    cov[4, 2, 2] = np.radians(6.0) ** 2  # heading too uncertain
    tr = {"cov": cov, "fit": np.array([0.5, 0.5, -2.5, 0.5, 0.5, 0.5]), "cluster_weight": np.array([1, 1, 1, 1, 1, .8]),
          "tracking": np.ones(6, bool), "lost": np.zeros(6, bool), "stepped": np.array([1, 1, 1, 1, 1, 1], bool),
          "steps": np.arange(1, 7)}
    ok, rej = confident(tr, LabelCriteria(settle_steps=1), -2.0)
    assert ok.tolist() == [False, True, False, False, False, False]
    assert rej == {"settle": 1, "status": 0, "max_std_m": 1, "max_std_deg": 1, "fit": 1, "cluster_weight": 1,
                   "stop_at_lost": 0, "clean_start": 0}
    tr["stepped"][1] = False  # no filter step on frame 1: not labelled
    assert not confident(tr, LabelCriteria(settle_steps=1), -2.0)[0].any()
    tr["stepped"][1], tr["lost"][2] = True, True  # a 'lost' verdict ends the labels ...
    tr["fit"][2], tr["cov"][3:5], tr["cluster_weight"][5] = 0.5, cov[0], 1.0
    assert confident(tr, LabelCriteria(settle_steps=1), -2.0)[0].tolist() == [False, True] + [False] * 4
    ok = confident(tr, LabelCriteria(settle_steps=1, stop_at_lost=False), -2.0)[0]
    assert ok.tolist() == [False, True, True, True, True, True]  # ... unless stop_at_lost is off
    tr["fit"][1] = -3.0  # a low fit in the settle window (steps 1..2): the start is not trusted
    ok, rej = confident(tr, LabelCriteria(settle_steps=1, stop_at_lost=False), -2.0)
    assert not ok.any() and rej["clean_start"] == 6
    assert confident(tr, LabelCriteria(settle_steps=1, stop_at_lost=False, clean_start=False), -2.0)[0].sum() == 4


def test_frames_fraction_parsing():
    assert parse_frames("0:0.6") == (0, 0.6) and isinstance(parse_frames("0:0.6")[0], int)
    assert parse_frames("100:200") == (100, 200) and parse_frames(":0.5") == (None, 0.5)
    assert parse_frames(None) == parse_frames("") == (None, None) and parse_frames("0.25:") == (0.25, None)
    assert resolve_frames((0, 0.6), 300) == (0, 180) and resolve_frames((0.5, 1.0), 301) == (150, 301)
    assert resolve_frames((100, 200), 300) == (100, 200) and resolve_frames((None, None), 7) == (0, 7)
    assert resolve_frames(parse_frames("0:1"), 300) == (0, 1)  # digits only: an index, not "all"
    for bad in ("0:0.6:1", "a:b", "0;1"):
        with pytest.raises(InputError, match="--frames"):
            parse_frames(bad)
    for bad in ((0, 1.5), (0, 301), (-1, 10), (0.6, 0.2), (5, 5), (0.0, float("nan"))):
        with pytest.raises(InputError, match="--frames"):
            resolve_frames(bad, 300)


def test_frames_range_and_start_from_gt(source, tmp_path):
    """Only the selected frames are labelled; --start-from-gt reads the first selected frame's pose only."""
    gt = source[1][3]
    rep = label_sequence(source[0], None, tmp_path / "o", frames=(0.5, 1.0), start_from_gt=True, params=PARAMS,
                         val_share=0.0, every=3, progress=False)
    assert rep["frames"] == [150, 300] and rep["frames_selected"] == 150
    assert rep["start"]["pose"] == gt[150].tolist() and rep["start"]["from"] == "ground truth of frame 150"
    kept = np.array(rep["source_frames"]["train"])
    assert rep["source_frames"]["val"] == [] and kept.min() >= 150 + 20 and kept.max() < 300
    assert rep["frames_kept"] == int(np.ceil(rep["frames_confident"] / 3))
    assert Dataset(tmp_path / "o").split_names("val") == []
    with pytest.raises(InputError, match=r"--frames .*out of range"):
        label_sequence(source[0], MAP, tmp_path / "x", frames=(0, 400), start_from_gt=True, progress=False)
    assert not (tmp_path / "x").exists()


def test_bad_inputs_fail_clearly(source, tmp_path):
    src, gt0 = source[0], source[1][3][0]
    with pytest.raises(ConfigError, match="known start.*cold start"):
        label_sequence(src, MAP, tmp_path / "o", progress=False)
    with pytest.raises(ConfigError, match="exactly one known start"):
        label_sequence(src, MAP, tmp_path / "o", start=gt0, start_from_gt=True, progress=False)
    blocked = OccupancyGrid(np.full((20, 20), 100, np.int16), 0.1, (0.0, 0.0, 0.0)).save(tmp_path / "full.yaml")
    with pytest.raises(MapError, match=r"full\.yaml: the map has no free space"):
        label_sequence(src, blocked, tmp_path / "o", start=gt0, progress=False)
    (tmp_path / "mine").mkdir()
    with pytest.raises(InputError, match="not an earlier label output"):
        label_sequence(src, MAP, tmp_path / "mine", start=gt0, progress=False)
    with pytest.raises(InputError, match="replace the source"):
        label_sequence(src, MAP, src.parent, start=gt0, progress=False)
    with pytest.raises(ConfigError, match="criteria.max_std_m"):
        LabelCriteria(max_std_m=0.0)
    assert not (tmp_path / "o").exists()


def test_images_and_per_frame_angles_are_carried_and_no_gt_means_no_score(tmp_path):
    """A version-2 source with a camera and no ground truth: images and angle_min travel with the kept frames."""
    times, ranges, odom, gt = _frames()
    cam = CameraSpec(width_px=6, height_px=4)
    images = np.random.default_rng(0).integers(0, 256, (N, 4, 6, 3), dtype=np.uint8)
    angle_min = np.full(N, LIDAR.angle_min_rad)
    src = write_sequence(tmp_path / "cam", LIDAR, cam, MAP, times, ranges, odom, images=images, angle_min=angle_min)
    with pytest.raises(InputError, match="no ground truth"):
        label_sequence(src, MAP, tmp_path / "o", start_from_gt=True, progress=False)
    rep = label_sequence(src, MAP, tmp_path / "o", frames=(0, 120), start=gt[0], params=PARAMS, progress=False)
    assert rep["label_error"] is None and rep["track_error"] is None and rep["frames_kept"] == 100
    s = SequenceReader(tmp_path / "o" / "cam_train")
    idx = np.array(rep["source_frames"]["train"])
    assert s.header["version"] == 2 and s.camera == cam
    np.testing.assert_array_equal(s.images, images[idx])
    np.testing.assert_array_equal(s.angle_min, angle_min[idx])


def test_cli_label(source, tmp_path, capsys):
    out = tmp_path / "cli"
    rc = main(["label", "--sequence", str(source[0]), "--map", str(MAP), "--out", str(out), "--frames", "0:0.5",
               "--start-from-gt", "--quiet", "--seed", "2"])
    text = capsys.readouterr().out
    assert rc == 0 and "kept" in text and "label error" in text and "scoring only" in text
    assert json.loads((out / REPORT_NAME).read_text())["frames"] == [0, 150]
    rc = main(["label", "--sequence", str(source[0]), "--out", str(tmp_path / "bad"), "--start", "9.5,1.6,1.0",
               "--quiet"])
    assert rc == 1 and "no confident frame" in capsys.readouterr().err and not (tmp_path / "bad").exists()
